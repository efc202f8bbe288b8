// DP against the analytic oracles (src/ski/README.md §Test oracles; coarse meshes, the fine ones
// are in slow_test.cpp), re-simulation, symmetry and model interchangeability.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/segment_model.hpp"
#include "ski/solve_option.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

using test::options_for;

constexpr double kCycloidT = 6.0943;
constexpr double kChainT = 6.786456271;

/** Time along the brachistochrone between two points of one cycloid whose cusp lies on y = 0
 *  (the skier starts from rest on y = 0, so the speed at depth y is sqrt(2 g' y) on every leg):
 *  the cycloid x = x0 + r (th - sin th), y = r (1 - cos th) through both with th_a < th_b, time
 *  (th_b - th_a) sqrt(r / g'). Found by scanning r for a sign change and bisecting. */
double cycloid_leg_time(double xa, double ya, double xb, double yb, double slope_deg) {
  const double gp = 9.81 * std::sin(slope_deg * M_PI / 180), dx = std::fabs(xb - xa);
  double best = std::numeric_limits<double>::infinity();
  for (int branch = 0; branch < 4; ++branch) {  // each end before or after the cycloid's bottom
    const auto theta = [&](double y, double r, bool after) {
      const double t = std::acos(std::clamp(1 - y / r, -1.0, 1.0));
      return after ? 2 * M_PI - t : t;
    };
    const auto f = [&](double r) {
      const double ta = theta(ya, r, branch & 1), tb = theta(yb, r, branch & 2);
      return r * ((tb - std::sin(tb)) - (ta - std::sin(ta))) - dx;
    };
    double lo = std::max(ya, yb) / 2 * (1 + 1e-12);
    for (double hi = lo * 1.01; hi < 1e4; lo = hi, hi *= 1.01) {
      if ((f(lo) < 0) == (f(hi) < 0)) continue;
      double a = lo, b = hi;
      for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        ((f(a) < 0) == (f(m) < 0) ? a : b) = m;
      }
      const double r = 0.5 * (a + b);
      const double ta = theta(ya, r, branch & 1), tb = theta(yb, r, branch & 2);
      if (tb > ta) best = std::min(best, (tb - ta) * std::sqrt(r / gp));
    }
  }
  return best;
}

TEST(Dp, CycloidOracleValue) {
  EXPECT_NEAR(test::cycloid_time(30, 20, 15), kCycloidT, 5e-5);
  // Chain of cycloids: each leg a cycloid arc with its cusp on y = 0; the sum over the legs of
  // the embedded course (start, its three gates, the finish point) is the total of the chain oracle
  // (src/ski/README.md §Test oracles).
  const Course c = load_course("embedded:chain-of-cycloids");
  ASSERT_EQ(c.gates.size(), 3u);
  std::vector<std::pair<double, double>> pts = {{c.start_x_m, c.start_y_m}};
  for (const Gate& g : c.gates) pts.emplace_back(g.x_m, g.y_m);
  pts.emplace_back(c.finish_x_min_m, c.finish_y_m);
  ASSERT_EQ(c.finish_x_min_m, c.finish_x_max_m);
  double total = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    total += cycloid_leg_time(pts[i].first, pts[i].second, pts[i + 1].first, pts[i + 1].second,
                              c.slope_deg);
  }
  EXPECT_NEAR(total, kChainT, 1e-6);
  // the first leg starts at a cusp: the single-cycloid formula gives the same time
  EXPECT_NEAR(cycloid_leg_time(0, 0, 30, 20, 15), test::cycloid_time(30, 20, 15), 1e-9);
}

/** A row at depth y with nodes at xs (ascending). */
MeshRow row(RowKind kind, double y, std::vector<double> xs) {
  MeshRow r;
  r.kind = kind;
  r.y_m = y;
  r.x_min_m = xs.front();
  r.x_max_m = xs.back();
  r.x_m = std::move(xs);
  return r;
}

TEST(Dp, PredecessorTiesGoToTheLowestIndex) {
  // Mirror images away from the start row: start (0, 0); row 1 x = -5, +5; row 2 x = 0; finish
  // (0, 30). Both lines take the same time to the bit, and the tie is decided in the relaxation
  // of row 3's edge, whose predecessors are row 1's two nodes (not in the final scan, whose row
  // has one edge): ties go to the lowest predecessor index (README: strict less-than).
  Mesh m;
  m.rows = {row(RowKind::kStart, 0, {0}), row(RowKind::kBetween, 10, {-5, 5}),
            row(RowKind::kBetween, 20, {0}), row(RowKind::kFinish, 30, {0})};
  m.columns = 2;
  m.rows_between = 2;
  for (const bool no_elimination : {false, true}) {
    for (const double mu : {0.0, 0.08}) {
      SCOPED_TRACE(std::to_string(no_elimination) + " mu " + std::to_string(mu));
      DpOptions o;
      o.slope_deg = 15;
      o.skier.mu = mu;
      o.no_elimination = no_elimination;
      const DpSolution left = simulate_line(m, o, {0, 0, 0, 0});
      const DpSolution right = simulate_line(m, o, {0, 1, 0, 0});
      ASSERT_TRUE(left.feasible);
      ASSERT_EQ(left.time_s, right.time_s);  // a true tie
      const DpSolution s = solve_dp_serial(m, o);
      ASSERT_TRUE(s.feasible);
      EXPECT_EQ(s.nodes, (std::vector<int>{0, 0, 0, 0}));
      EXPECT_EQ(s.time_s, left.time_s);
    }
  }
}

TEST(Dp, CycloidApproachedFromAboveAsTheMeshRefines) {
  const Course c = load_course("embedded:cycloid");
  const double exact = test::cycloid_time(30, 20, 15);
  double prev = 1e9;
  for (int cols : {16, 32, 64}) {
    const Mesh m = build_mesh(c, cols, 8);
    const DpSolution s = solve_dp_serial(m, options_for(c, true));
    ASSERT_TRUE(s.feasible);
    EXPECT_GT(s.time_s, exact) << cols;
    EXPECT_LT(s.time_s, prev + 1e-12) << cols;
    prev = s.time_s;
  }
  EXPECT_LT(prev, exact * 1.01);
}

TEST(Dp, ChainOfCycloidsApproachedFromAbove) {
  const Course c = load_course("embedded:chain-of-cycloids");
  const Mesh m = build_mesh(c, 48, 6);
  const DpSolution s = solve_dp_serial(m, options_for(c, true));
  ASSERT_TRUE(s.feasible);
  EXPECT_GT(s.time_s, kChainT);
  EXPECT_LT(s.time_s, kChainT * 1.01);
}

TEST(Dp, FrictionBrachistochroneApproachedFromAbove) {
  const Course c = load_course("embedded:friction-brachistochrone");
  const double expected[] = {5.0565788, 5.6192173, 6.8561801};
  const double mus[] = {0.0, 0.05, 0.12};
  for (int q = 0; q < 3; ++q) {
    DpOptions o = options_for(c, true);
    o.skier.mu = mus[q];
    const DpSolution s = solve_dp_serial(build_mesh(c, 48, 8), o);
    ASSERT_TRUE(s.feasible);
    EXPECT_GT(s.time_s, expected[q]) << mus[q];
    EXPECT_LT(s.time_s, expected[q] * 1.005) << mus[q];
  }
}

TEST(Dp, StraightFallMatchesClosedForm) {
  const Course c = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": -5, "x_max": 5},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": 0, "x_max": 0, "y": 40},
      "skier": {"mu": 0, "k": 0})");
  const Mesh m = build_mesh(c, 9, 3);  // x = 0 is a column of every between row
  const DpSolution s = solve_dp_serial(m, options_for(c, false));
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.time_s, std::sqrt(2 * 40 / (9.81 * std::sin(15 * M_PI / 180))), 1e-12);
  for (int r = 0; r < m.row_count(); ++r) EXPECT_EQ(m.rows[r].x_m[s.nodes[r]], 0.0);
  // With friction and drag: the closed-form value of one 40 m segment.
  DpOptions o = options_for(c, false);
  o.skier.mu = 0.1;
  o.skier.k_per_m = 0.01;
  const DpSolution f = solve_dp_serial(m, o);
  const SegmentResult one = simulate_closed(40, segment_acceleration(9.81, 15, 0.1, 1.0), 0.01, 0);
  ASSERT_TRUE(f.feasible);
  EXPECT_NEAR(f.time_s, one.t_s, 1e-11 * one.t_s);
  EXPECT_NEAR(f.v_in_mps.back(), one.v1_mps, 1e-11 * one.v1_mps);
}

TEST(Dp, EnergyConservedWithoutFrictionOrDrag) {
  const Course c = load_course("embedded:gs-unsymmetric");
  const Mesh m = build_mesh(c, 12, 2);
  const DpSolution s = solve_dp_serial(m, options_for(c, true));
  ASSERT_TRUE(s.feasible);
  const double gs = 9.81 * std::sin(15 * M_PI / 180);
  for (int r = 0; r < m.row_count(); ++r) {
    EXPECT_NEAR(s.v_in_mps[r], std::sqrt(2 * gs * m.rows[r].y_m), 1e-9) << r;
  }
}

TEST(Dp, ResimulatingTheLineReproducesItsTime) {
  for (const char* name : {"embedded:gs-unsymmetric-friction", "embedded:gs-symmetric-realistic",
                           "embedded:gs-unsymmetric", "embedded:chain-of-cycloids"}) {
    const Course c = load_course(name);
    const Mesh m = build_mesh(c, 9, 2);
    for (bool ne : {false, true}) {
      const DpSolution s = solve_dp_serial(m, options_for(c, ne));
      ASSERT_TRUE(s.feasible) << name;
      const DpSolution again = simulate_line(m, options_for(c, ne), s.nodes);
      ASSERT_TRUE(again.feasible);
      // Bit-identical: the vectorised loops perform closed_evaluate's operations exactly.
      EXPECT_EQ(again.time_s, s.time_s) << name;
      const DpSolution x = solve_dp_serial(m, options_for(c, ne, true));
      ASSERT_TRUE(x.feasible);
      EXPECT_EQ(simulate_line(m, options_for(c, ne), x.nodes).time_s, x.time_s) << name;
      // Times increase along the line and the splits are the row times.
      for (std::size_t r = 1; r < s.t_s.size(); ++r) EXPECT_GT(s.t_s[r], s.t_s[r - 1]);
      EXPECT_EQ(s.t_s.back(), s.time_s);
    }
  }
}

TEST(Dp, EliminationNeverBeatsNoElimination) {
  for (const char* name : {"embedded:gs-unsymmetric", "embedded:gs-symmetric-friction"}) {
    const Course c = load_course(name);
    const Mesh m = build_mesh(c, 10, 2);
    const DpSolution with = solve_dp_serial(m, options_for(c, false));
    const DpSolution without = solve_dp_serial(m, options_for(c, true));
    ASSERT_TRUE(with.feasible && without.feasible);
    EXPECT_GE(with.time_s, without.time_s);
  }
}

Course mirrored(const Course& c) {
  Course m = c;
  m.corridor_x_min_m = -c.corridor_x_max_m;
  m.corridor_x_max_m = -c.corridor_x_min_m;
  m.start_x_m = -c.start_x_m;
  m.finish_x_min_m = -c.finish_x_max_m;
  m.finish_x_max_m = -c.finish_x_min_m;
  for (Gate& g : m.gates) {
    g.x_m = -g.x_m;
    const double lo = g.line_x_min_m;
    g.line_x_min_m = -g.line_x_max_m;
    g.line_x_max_m = -lo;
    if (g.pass == GatePass::kLeft)
      g.pass = GatePass::kRight;
    else if (g.pass == GatePass::kRight)
      g.pass = GatePass::kLeft;
  }
  return m;
}

TEST(Dp, MirroredCourseGivesTheMirroredLine) {
  const Course c = load_course("embedded:gs-unsymmetric-realistic");
  const Course mc = mirrored(c);
  const Mesh m = build_mesh(c, 11, 2), mm = build_mesh(mc, 11, 2);
  for (bool ne : {false, true}) {
    const DpSolution a = solve_dp_serial(m, options_for(c, ne));
    const DpSolution b = solve_dp_serial(mm, options_for(mc, ne));
    ASSERT_TRUE(a.feasible && b.feasible);
    EXPECT_NEAR(a.time_s, b.time_s, 1e-9 * a.time_s);
    for (int r = 0; r < m.row_count(); ++r) {
      EXPECT_EQ(b.nodes[r], m.size(r) - 1 - a.nodes[r]) << "row " << r;
      EXPECT_NEAR(mm.rows[r].x_m[b.nodes[r]], -m.rows[r].x_m[a.nodes[r]], 1e-12);
    }
  }
}

TEST(Dp, NumericModelChoosesTheSameLine) {
  const Course c = test::penalty_course("embedded:gs-unsymmetric-friction");
  const Mesh m = build_mesh(c, 6, 1);
  DpOptions closed = options_for(c, false), numeric = options_for(c, false);
  numeric.model = SegmentModelKind::kNumeric;
  const DpSolution a = solve_dp_serial(m, closed), b = solve_dp_serial(m, numeric);
  ASSERT_TRUE(a.feasible && b.feasible);
  EXPECT_NEAR(a.time_s, b.time_s, 1e-9 * a.time_s);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_LT(b.simulations, a.simulations);  // the rest-segment group is simulated once per edge
}

TEST(Dp, NoFeasibleLineIsReportedNotThrown) {
  // So much friction that the skier cannot start on any segment.
  const Course c = test::course_from(R"("slope_deg": 5, "corridor": {"x_min": -5, "x_max": 5},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": -1, "x_max": 1, "y": 20},
      "skier": {"mu": 0.5})");
  const DpSolution s = solve_dp_serial(build_mesh(c, 4, 1), options_for(c, false));
  EXPECT_FALSE(s.feasible);
  EXPECT_GT(s.simulations, 0);
  const DpSolution e = solve_dp_serial(build_mesh(c, 4, 1), options_for(c, false, true));
  EXPECT_FALSE(e.feasible);
}

TEST(Dp, ExactTiesGoToTheLowestIndex) {
  // Mirror-image lines through x = -1 and x = +1 take bit-identical times (dx = -1 and +1).
  const Course c = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": -1, "x_max": 1},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": -1, "x_max": 1, "y": 10})");
  const DpSolution last = solve_dp_serial(build_mesh(c, 2, 0), options_for(c, false));
  ASSERT_TRUE(last.feasible);
  EXPECT_EQ(last.nodes[1], 0);  // least T in the last row: lowest (i, j)
  const Course p = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": -1, "x_max": 1},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": 0, "x_max": 0, "y": 10})");
  for (bool exact : {false, true}) {
    const DpSolution s = solve_dp_serial(build_mesh(p, 2, 1), options_for(p, false, exact));
    ASSERT_TRUE(s.feasible);
    EXPECT_EQ(s.nodes[1], 0) << exact;  // predecessor tie: lowest k
  }
}

TEST(Dp, ReportsProgressOncePerRow) {
  const Course c = load_course("embedded:cycloid");
  const Mesh m = build_mesh(c, 4, 3);
  for (bool exact : {false, true}) {
    DpOptions o = options_for(c, true, exact);
    std::vector<int> done;
    o.progress = [&](int d, int total) {
      EXPECT_EQ(total, m.row_count() - 1);
      done.push_back(d);
    };
    (void)solve_dp_serial(m, o);
    ASSERT_EQ(done.size(), static_cast<std::size_t>(m.row_count() - 1));
    for (std::size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], static_cast<int>(i) + 1);
  }
}

TEST(Dp, TurnFactorOfEq29) {
  const TurnPenalty p{0.98, 0.5, 4};
  EXPECT_EQ(turn_factor(p, false, 0.99), 1.0);
  EXPECT_EQ(turn_factor(p, false, 0.98), 1.0);
  EXPECT_DOUBLE_EQ(turn_factor(p, false, 0.8), 0.8 * 0.8 * 0.8 * 0.8);
  EXPECT_EQ(turn_factor(p, false, 0.5), 0.0);
  EXPECT_EQ(turn_factor(p, false, -1), 0.0);
  EXPECT_EQ(turn_factor(p, true, -1), 1.0);
  const TurnPenalty q{0.98, 0.5, 2.5};
  EXPECT_DOUBLE_EQ(turn_factor(q, false, 0.8), std::pow(0.8, 2.5));
  // Both sides of each threshold, for every specialised integer power and a fractional one:
  // free at upper, the power law one ulp below it; stopped at lower, moving one ulp above it.
  for (const double power : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 2.5}) {
    SCOPED_TRACE(power);
    const TurnPenalty t{0.98, 0.5, power};
    const double below_upper = std::nextafter(0.98, 0.0), above_lower = std::nextafter(0.5, 1.0);
    EXPECT_EQ(turn_factor(t, false, 0.98), 1.0);
    EXPECT_NEAR(turn_factor(t, false, below_upper), std::pow(0.98, power), 1e-12);
    EXPECT_LT(turn_factor(t, false, below_upper), 1.0);
    EXPECT_EQ(turn_factor(t, false, 0.5), 0.0);
    EXPECT_NEAR(turn_factor(t, false, above_lower), std::pow(0.5, power), 1e-12);
    EXPECT_GT(turn_factor(t, false, above_lower), 0.0);
  }
}

// Exact mode's label limit (README: a solve making more labels stops with an error naming the
// limit) holds at its boundary: a limit equal to the labels the solve makes lets it finish with
// the same line, one label less stops it with OptionError(kExact) naming the limit.
TEST(Dp, ExactLabelLimitIsExactAtItsBoundary) {
  const Course c = load_course("embedded:cycloid");
  const Mesh m = build_mesh(c, 8, 3);
  DpOptions o = options_for(c, false, true);
  EXPECT_EQ(o.max_labels, kMaxExactLabels);
  const DpSolution full = solve_dp_serial(m, o);
  ASSERT_TRUE(full.feasible);
  ASSERT_GT(full.labels, 10);
  o.max_labels = full.labels;
  const DpSolution at = solve_dp_serial(m, o);
  EXPECT_EQ(at.nodes, full.nodes);
  EXPECT_EQ(at.labels, full.labels);
  o.max_labels = full.labels - 1;
  try {
    (void)solve_dp_serial(m, o);
    ADD_FAILURE() << "no error one label under the limit";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), SolveOption::kExact);
    EXPECT_NE(std::string(e.what()).find("needs more than " + std::to_string(full.labels - 1) +
                                         " Pareto labels"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace optiline::ski
