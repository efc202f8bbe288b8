// The radius turn model (turn_model.hpp) against independent oracles: lines on a circle timed by
// hand (the Menger radius of three points on a circle is its radius), brute force over every line
// of tiny meshes timed by an independent re-timer (the area formula of the Menger curvature and
// the RK45 segment integrator, not the engine's rule or closed form), the polished answer
// re-timed the same way, and the course and option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "core/errors.hpp"
#include "ski/carving.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski/segment_model.hpp"
#include "ski/solve_option.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

using test::options_for;
constexpr double kInf = std::numeric_limits<double>::infinity();

/** Independent timing of the polyline (x[r], y[r]) under the radius model: Menger radius from
 *  the triangle's area (carving.cpp), speed capped at sqrt(a R), segments by RK45. */
double oracle_time(const std::vector<double>& x, const std::vector<double>& y, const Course& c) {
  const double g = c.skier.g_mps2, alpha = c.slope_deg * M_PI / 180;
  const double a_carved = c.turn.max_lateral_g > 0 ? c.turn.max_lateral_g * g : kInf;
  const double a_skid = c.turn.skid_lateral_g * g;
  double t = 0, v = 0;
  for (std::size_t e = 0; e + 1 < x.size(); ++e) {
    double v0 = 0;
    if (e > 0) {
      const double kappa = menger_curvature(x[e - 1], y[e - 1], x[e], y[e], x[e + 1], y[e + 1]);
      const double radius = kappa > 0 ? 1 / kappa : kInf;
      const double a = radius >= c.turn.min_radius_m ? a_carved : a_skid;
      v0 = std::min(c.skier.carry * v, std::sqrt(a * radius));
    }
    const double dx = x[e + 1] - x[e], dy = y[e + 1] - y[e];
    const double l = std::hypot(dx, dy);
    const double acc = g * std::sin(alpha) * dy / l - g * c.skier.mu * std::cos(alpha);
    const SegmentResult r = simulate_numeric(l, acc, c.skier.k_per_m, v0, 1e-12);
    if (!r.feasible) return kInf;
    t += r.t_s;
    v = r.v1_mps;
  }
  return t;
}

/** Shortest text that reads back as the same double. */
std::string exact_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/** Points on a circle of radius r0 centred at (r0, 0), through the start (0, 0), at angles
 *  i * dth: "through" gates, the last the finish point. */
Course circle_course(double r0, double dth, int n, const std::string& turn) {
  std::string gates;
  for (int i = 1; i < n; ++i) {
    const double th = i * dth;
    gates += std::string(i > 1 ? ", " : "") + "{\"x\": " + exact_text(r0 * (1 - std::cos(th))) +
             ", \"y\": " + exact_text(r0 * std::sin(th)) + ", \"pass\": \"through\"}";
  }
  const double th = n * dth;
  const std::string fx = exact_text(r0 * (1 - std::cos(th)));
  return test::course_from(
      "\"slope_deg\": 15, \"corridor\": {\"x_min\": -1, \"x_max\": " + std::to_string(r0 + 1) +
      "}, \"start\": {\"x\": 0, \"y\": 0}, \"gates\": [" + gates +
      "], \"finish\": {\"x_min\": " + fx + ", \"x_max\": " + fx +
      ", \"y\": " + exact_text(r0 * std::sin(th)) + "}, \"turn\": " + turn);
}

/** Hand timing of the circle course's single line with mu = k = 0: v0 = min(v, cap) at every
 *  interior node, t = 2 l / (v0 + v1), v1^2 = v0^2 + 2 a l. */
double hand_time(const Mesh& m, double cap) {
  const double gs = 9.81 * std::sin(15 * M_PI / 180);
  double t = 0, v = 0;
  for (int e = 0; e + 1 < m.row_count(); ++e) {
    const MeshRow& a = m.rows[static_cast<std::size_t>(e)];
    const MeshRow& b = m.rows[static_cast<std::size_t>(e + 1)];
    const double dx = b.x_m[0] - a.x_m[0], dy = b.y_m - a.y_m;
    const double l = std::hypot(dx, dy);
    const double v0 = e == 0 ? 0.0 : std::min(v, cap);
    const double v1 = std::sqrt(v0 * v0 + 2 * gs * dy / l * l);
    t += 2 * l / (v0 + v1);
    v = v1;
  }
  return t;
}

double dp_time(const Course& c) {
  const DpSolution s = solve_dp_serial(build_mesh(c, 2, 0), options_for(c));
  return s.feasible ? s.time_s : kInf;
}

TEST(TurnRadius, LineOnACircleCarvedBelowItsRadiusStopsAboveIt) {
  constexpr double kR0 = 20;
  // Carved (R_min just under the circle's radius): no speed lost, the no-elimination time.
  const Course carved =
      circle_course(kR0, 0.15, 8, R"({"model": "radius", "min_radius_m": 19.98})");
  const Mesh m = build_mesh(carved, 2, 0);
  EXPECT_NEAR(dp_time(carved), hand_time(m, kInf), 1e-12 * hand_time(m, kInf));
  EXPECT_EQ(dp_time(carved), solve_dp_serial(m, options_for(carved, true)).time_s);
  // Just over it: every interior node is too tight and the skier stops there.
  const Course tight = circle_course(kR0, 0.15, 8, R"({"model": "radius", "min_radius_m": 20.02})");
  EXPECT_NEAR(dp_time(tight), hand_time(m, 0), 1e-12 * hand_time(m, 0));
  EXPECT_GT(dp_time(tight), 1.5 * dp_time(carved));
  // ... unless a skidded turn holds 0.2 g: the speed is capped at sqrt(0.5 g R0).
  const Course skid = circle_course(
      kR0, 0.15, 8, R"({"model": "radius", "min_radius_m": 20.02, "skid_lateral_g": 0.2})");
  const double cap_skid = std::sqrt(0.2 * 9.81 * kR0);
  EXPECT_NEAR(dp_time(skid), hand_time(m, cap_skid), 1e-12 * hand_time(m, cap_skid));
  EXPECT_GT(dp_time(skid), dp_time(carved) * 1.001);
  EXPECT_LT(dp_time(skid), dp_time(tight));
}

TEST(TurnRadius, LateralLimitCapsTheSpeedAtSqrtARadius) {
  constexpr double kR0 = 20;
  // 0.4 g at 20 m holds 8.86 m/s, which the skier passes after about 15 m of descent.
  const Course c = circle_course(
      kR0, 0.15, 8, R"({"model": "radius", "min_radius_m": 19.98, "max_lateral_g": 0.4})");
  const Mesh m = build_mesh(c, 2, 0);
  const double cap = std::sqrt(0.4 * 9.81 * kR0);
  EXPECT_NEAR(dp_time(c), hand_time(m, cap), 1e-12 * hand_time(m, cap));
  EXPECT_GT(dp_time(c), hand_time(m, kInf) * 1.001);  // the cap binds
  // A limit the line never reaches changes nothing.
  const Course loose = circle_course(
      kR0, 0.15, 8, R"({"model": "radius", "min_radius_m": 19.98, "max_lateral_g": 5})");
  EXPECT_NEAR(dp_time(loose), hand_time(m, kInf), 1e-12 * hand_time(m, kInf));
}

/** A random tiny course under the radius model: C <= 4, R <= 6. */
Course random_tiny(std::mt19937& rng, int variant) {
  // Steps of 4-10 m; every gate "right" or "left" (a radius binds at a pole).
  Course c = test::random_tiny_course(
      rng, {.step_min_m = 4, .step_span_m = 6, .through = 0, .mu_max_pct = 12, .k_max_pct = 5});
  std::uniform_real_distribution<double> u(0, 1);
  c.turn = TurnModel::defaults(TurnModelKind::kRadius);
  c.turn.min_radius_m = 2 + 12 * u(rng);  // binding on these 4-10 m rows
  c.turn.max_lateral_g = variant >= 1 ? 0.3 + 1.5 * u(rng) : 0;
  c.turn.skid_lateral_g = variant == 2 ? 0.2 + 0.6 * u(rng) : 0;
  return c;
}

TEST(TurnRadius, ExactModeIsTheBruteForceOptimumOnTinyMeshes) {
  std::mt19937 rng(20140901u);
  int binding = 0;
  for (int trial = 0; trial < 90; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Course c = random_tiny(rng, trial % 3);
    const Mesh m = build_mesh(c, 3 + trial % 2, c.gates.size() == 1 ? 1 : 0);
    // Independent brute force: every line, timed by the oracle.
    double best = kInf;
    std::vector<int> nodes(static_cast<std::size_t>(m.row_count()), 0);
    std::vector<double> x(nodes.size()), y(nodes.size());
    while (true) {
      for (std::size_t r = 0; r < nodes.size(); ++r) {
        x[r] = m.rows[r].x_m[static_cast<std::size_t>(nodes[r])];
        y[r] = m.rows[r].y_m;
      }
      best = std::min(best, oracle_time(x, y, c));
      int r = m.row_count() - 1;
      for (; r >= 0; --r) {
        if (++nodes[static_cast<std::size_t>(r)] < m.size(r)) break;
        nodes[static_cast<std::size_t>(r)] = 0;
      }
      if (r < 0) break;
    }
    const DpSolution exact = solve_dp_serial(m, options_for(c, false, true));
    const DpSolution heuristic = solve_dp_serial(m, options_for(c));
    ASSERT_EQ(exact.feasible, std::isfinite(best));
    if (!exact.feasible) continue;
    EXPECT_NEAR(exact.time_s, best, 1e-9 * best);
    EXPECT_GE(heuristic.time_s, best * (1 - 1e-9));
    const DpSolution free_line = solve_dp_serial(m, options_for(c, true));
    binding += exact.time_s > free_line.time_s * (1 + 1e-9);
  }
  EXPECT_GT(binding, 20);  // the radius rule changes most of these answers
}

TEST(TurnRadius, PolishedAnswerRespectsTheRadiusAndReTimesIndependently) {
  Course c = load_course("embedded:gs-unsymmetric");
  c.turn = TurnModel::defaults(TurnModelKind::kRadius);
  const model::SkiResult r = solve_course(c, test::serial_options(32, 5));
  ASSERT_TRUE(r.time_s);
  std::vector<double> x, y;
  for (const model::SkiNode& n : r.line) {
    x.push_back(n.x);
    y.push_back(n.y);
  }
  EXPECT_NEAR(*r.time_s, oracle_time(x, y, c), 1e-9 * *r.time_s);
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    EXPECT_LE(menger_curvature(x[i - 1], y[i - 1], x[i], y[i], x[i + 1], y[i + 1]),
              (1 + 1e-9) / kDefaultMinRadiusM)
        << "node " << i;
  // Never below the no-elimination bound, and never worse than the discrete search.
  ASSERT_TRUE(r.no_elimination.time_s);
  EXPECT_GT(*r.time_s, *r.no_elimination.time_s);
  // The passes before "rows" ran on the search's rows (a different discretisation); from there
  // on the time never rises.
  ASSERT_LT(r.refinement.search_rows_between, 5);
  bool on_mesh = false;
  for (const model::SkiPass& p : r.refinement.passes) {
    on_mesh = on_mesh || p.kind == model::SkiPassKind::kRows;
    if (on_mesh) {
      EXPECT_LE(*r.time_s, *p.time_s * (1 + 1e-12)) << model::json_name(p.kind);
    }
  }
  EXPECT_EQ(r.course.turn_model, model::SkiTurnModel::kRadius);
  EXPECT_EQ(r.course.min_radius_m, 15);
}

TEST(TurnRadius, CourseFieldsAndErrors) {
  const std::string base =
      R"("slope_deg": 15, "corridor": {"x_min": -5, "x_max": 5}, "start": {"x": 0, "y": 0},
         "finish": {"x_min": -1, "x_max": 1, "y": 20}, )";
  const Course dflt = test::course_from(base + R"("turn": {"model": "radius"})");
  EXPECT_EQ(dflt.turn.kind, TurnModelKind::kRadius);
  EXPECT_EQ(dflt.turn.min_radius_m, 15);  // FIS GS 30 m sidecut at a 60 deg edge angle
  EXPECT_NEAR(kDefaultMinRadiusM, kFisGsSidecutRadiusM * std::cos(kCarveEdgeAngleDeg * M_PI / 180),
              1e-12);
  EXPECT_EQ(
      parse_course(R"({"format": "optiline-course/1", )" + base + R"("mesh": {"columns": 8}})", "t")
          .turn.kind,
      TurnModelKind::kCarve);  // the default since issue 22
  auto error_of = [&](const std::string& turn) -> std::string {
    try {
      test::course_from(base + "\"turn\": " + turn);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(R"({"model": "radius", "min_radius_m": -3})").find("#/turn/min_radius_m"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"model": "radius", "min_radius_m": 0})").find("(0, 1000]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"model": "radius", "max_lateral_g": -1})").find("#/turn/max_lateral_g"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"model": "bend"})").find("\"penalty\", \"radius\" or \"carve\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"min_radius_m": 12})").find("missing field \"model\""), std::string::npos);
  EXPECT_NE(error_of(R"({"model": "penalty", "min_radius_m": 12})").find("unknown field"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"model": "radius", "min_radius_m": 12, "max_lateral_g": 2})"), "");
}

TEST(TurnRadius, BadSolveOptionsAreOptionErrors) {
  Course c = load_course("embedded:gs-unsymmetric");
  c.turn = TurnModel::defaults(TurnModelKind::kPenalty);
  auto option_of = [&](const SolveOptions& o) -> int {
    try {
      solve_course(c, o);
    } catch (const OptionError& e) {
      return static_cast<int>(e.option());
    }
    return -1;
  };
  SolveOptions o;
  o.backend = model::Backend::kSerial;
  o.progress = false;
  o.min_radius_m = 12;  // the course uses eq. 29
  EXPECT_EQ(option_of(o), static_cast<int>(SolveOption::kMinRadius));
  o.turn_model = TurnModelKind::kRadius;
  o.min_radius_m = -1;
  EXPECT_EQ(option_of(o), static_cast<int>(SolveOption::kMinRadius));
  o.min_radius_m.reset();
  o.max_lateral_g = 0;
  EXPECT_EQ(option_of(o), static_cast<int>(SolveOption::kLateralAcceleration));
}

}  // namespace
}  // namespace optiline::ski
