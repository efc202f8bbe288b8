// Athlete runs against the optimal line (src/coach/README.md §Athlete runs): the issue's tests.
// Runs are made here by sampling a timed line exactly (each segment's position at a time found by
// bisection on the closed-form segment time), independent of the analysis' own curve and crossings.
#include <gtest/gtest.h>
#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <random>
#include <sstream>

#include "../ski/ski_test_support.hpp"
#include "coach/run_analysis.hpp"
#include "coach/run_track.hpp"
#include "coach/skier_fit.hpp"
#include "core/errors.hpp"
#include "ski/course_geo.hpp"
#include "ski/optimizer.hpp"
#include "ski/segment_model.hpp"

namespace optiline::coach {
namespace {

using ski::test::expect_error;

using ski::test::course_from;

// The realistic unsymmetric GS geometry with a turn penalty that lets a node turn up to 60 deg
// freely, so the optimal line's speed depends on its geometry only, which a GNSS track can
// show (eq. 29's per-node losses are invisible to any track).
const char* kCourse = R"("name": "runs test",
  "slope_deg": 15, "corridor": {"x_min": -15, "x_max": 15}, "start": {"x": 0, "y": 0},
  "gates": [{"x": 2, "y": 16, "pass": "right", "width": 8}, {"x": -3, "y": 33, "pass": "left", "width": 8},
            {"x": 3.5, "y": 49, "pass": "right", "width": 8}, {"x": -1.5, "y": 67, "pass": "left", "width": 8},
            {"x": 4, "y": 84, "pass": "right", "width": 8}],
  "finish": {"x_min": -5, "x_max": 5, "y": 100},
  "skier": {"mu": 0.05, "k": 0.003}, "penalty": {"upper": 0.5, "lower": 0.3, "power": 4},
  "mesh": {"columns": 33, "rows_between": 3},
  "geo": {"lat": 47.1, "lon": 11.3, "alt": 1500, "bearing_deg": 200})";

struct Fixture {
  ski::Course course = course_from(kCourse);
  model::SkiResult result = [this] {
    ski::SolveOptions o;
    o.backend = model::Backend::kSerial;
    o.progress = false;
    return ski::solve_course(course, o);
  }();
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/** Position at time t (since the start) along a timed line, exactly by the segment model. */
void position_at(const ski::Course& c, const std::vector<model::SkiNode>& line, double t, double& x,
                 double& y) {
  if (t <= 0) {
    x = line.front().x;
    y = line.front().y;
    return;
  }
  const double g_sin = c.skier.g_mps2 * std::sin(c.slope_deg * M_PI / 180);
  const double g_mu = c.skier.g_mps2 * c.skier.mu * std::cos(c.slope_deg * M_PI / 180);
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const auto& a = line[i];
    const auto& b = line[i + 1];
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    if (t > b.t_s && i + 2 < line.size()) continue;
    const double acc = g_sin * (b.y - a.y) / l - g_mu;
    double tau = t - a.t_s;
    if (t > b.t_s) {  // past the finish: straight on at the finish speed
      x = b.x + (b.x - a.x) / l * b.v_mps * (t - b.t_s);
      y = b.y + (b.y - a.y) / l * b.v_mps * (t - b.t_s);
      return;
    }
    double lo = 0, hi = l;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      const ski::SegmentResult r = ski::simulate_closed(mid, acc, c.skier.k_per_m, a.v_mps);
      (r.feasible && r.t_s < tau ? lo : hi) = mid;
    }
    const double f = 0.5 * (lo + hi) / l;
    x = a.x + f * (b.x - a.x);
    y = a.y + f * (b.y - a.y);
    return;
  }
}

/** A run along `line` at `hz`, 1 s past the finish, with the time inside [t_a, t_b] of the line
 *  stretched by `slow` (1: as the line), optional Gaussian noise (m). */
RunTrack sample(const ski::Course& c, const std::vector<model::SkiNode>& line, double hz,
                double t_a = 0, double t_b = 0, double slow = 1, double noise_m = 0,
                unsigned seed = 1) {
  RunTrack run;
  run.source = "sampled.csv";
  run.format = "csv";
  run.name = "sampled";
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  const double total = line.back().t_s + (slow - 1) * (t_b - t_a) + 1;
  for (int i = 0; i / hz <= total; ++i) {
    const double tau = i / hz;
    double t = tau;
    if (tau > t_a)
      t = tau <= t_a + slow * (t_b - t_a) ? t_a + (tau - t_a) / slow
                                          : tau - (slow - 1) * (t_b - t_a);
    double x = 0, y = 0;
    position_at(c, line, t, x, y);
    run.fixes.push_back({tau, x + noise_m * n01(rng), y + noise_m * n01(rng), i + 2});
  }
  return run;
}

std::string csv_of(const RunTrack& run) {
  std::ostringstream o;
  o.precision(10);
  o << "t_s,x_m,y_m\n";
  for (const auto& f : run.fixes) o << f.t_s << "," << f.x_m << "," << f.y_m << "\n";
  return o.str();
}

/** GPX 1.1 of a run on the fixture course, `segments` track segments, times from 10:00 UTC. */
std::string gpx_of(const RunTrack& run, int segments = 1, bool times = true) {
  const ski::Course& c = fixture().course;
  const ski::CourseProjection proj(*c.geo, c.slope_deg);
  std::ostringstream o;
  o.precision(12);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\" creator=\"test\" "
       "xmlns=\"http://www.topografix.com/GPX/1/1\">\n<metadata><name>Run A</name><author><name>"
       "Ada</name></author></metadata>\n<trk><name>ignored</name>\n<trkseg>\n";
  const std::size_t per = (run.fixes.size() + segments - 1) / segments;
  for (std::size_t i = 0; i < run.fixes.size(); ++i) {
    if (i > 0 && i % per == 0) o << "</trkseg>\n<trkseg>\n";
    double lat, lon, alt;
    proj.to_geo(run.fixes[i].x_m, run.fixes[i].y_m, lat, lon, alt);
    const double t = run.fixes[i].t_s;
    char ts[64];
    std::snprintf(ts, sizeof ts, "2026-01-31T10:%02d:%06.3fZ", static_cast<int>(t / 60),
                  std::fmod(t, 60.0));
    o << "<trkpt lat=\"" << lat << "\" lon=\"" << lon << "\"><ele>" << alt << "</ele>";
    if (times) o << "<time>" << ts << "</time>";
    o << "<extensions><hr>150</hr></extensions></trkpt>\n";
  }
  o << "</trkseg>\n</trk>\n</gpx>\n";
  return o.str();
}

using ski::test::sector_start;

TEST(Runs, OptimalLineSampledAt10HzMatchesAtEveryGate) {
  const auto& f = fixture();
  ASSERT_TRUE(f.result.time_s);
  const model::SkiRun run = analyse_run(f.course, f.result, sample(f.course, f.result.line, 10));
  EXPECT_TRUE(run.missed_gates.empty());
  ASSERT_EQ(run.gates.size(), f.course.gates.size());
  for (const auto& g : run.gates) {
    EXPECT_TRUE(g.passed) << "gate " << g.gate;
    EXPECT_NEAR(g.delta_s, 0, 0.05) << "gate " << g.gate;
    EXPECT_NEAR(g.optimal_t_s, f.result.splits[static_cast<std::size_t>(g.gate - 1)].t_s, 1e-12);
  }
  EXPECT_NEAR(run.time_s, *f.result.time_s, 0.05);
  ASSERT_TRUE(run.model_time_s);
  // The run's line is re-timed as the fastest line within its smoothing residual (line_band_m),
  // which on this 33-column mesh finds up to ~0.06 s; gates themselves are within 0.05 s.
  EXPECT_NEAR(*run.line_s, 0, 0.1);
  EXPECT_NEAR(*run.execution_s, 0, 0.1);
  EXPECT_NEAR(run.rate_hz, 10, 1e-6);
  // The path is the optimal line's: same length per sector within a few cm.
  for (const auto& s : run.sectors) EXPECT_NEAR(s.path_length_m, s.optimal_path_length_m, 0.1);
}

TEST(Runs, SlowedInOneSectorLosesFromThatSectorOnAsExecution) {
  const auto& f = fixture();
  const int slowed = 3;  // G2 -> G3
  const double t_a = sector_start(f.result, slowed), t_b = sector_start(f.result, slowed + 1);
  const double loss = 0.25 * (t_b - t_a);
  ASSERT_GT(loss, 0.3);
  const model::SkiRun run =
      analyse_run(f.course, f.result, sample(f.course, f.result.line, 10, t_a, t_b, 1.25));
  EXPECT_TRUE(run.missed_gates.empty());
  for (const auto& g : run.gates) {
    // Gate g ends sector g: on time before the slow sector, `loss` behind from its end on.
    EXPECT_NEAR(g.delta_s, g.gate < slowed ? 0.0 : loss, 0.05) << "gate " << g.gate;
  }
  for (const auto& s : run.sectors) {
    ASSERT_TRUE(s.line_s && s.execution_s);
    EXPECT_NEAR(*s.line_s, 0, 0.05) << "sector " << s.sector;
    EXPECT_NEAR(*s.execution_s, s.sector == slowed ? loss : 0.0, 0.05) << "sector " << s.sector;
  }
  EXPECT_NEAR(*run.execution_s, loss, 0.06);
  EXPECT_NEAR(run.time_s - run.optimal_time_s, loss, 0.06);
}

TEST(Runs, PoleOnTheWrongSideIsAMissedGateAndTheComparisonGoesOn) {
  const auto& f = fixture();
  // The optimal line bent round gate 3 (right pass, pole x = 3.5) on its left, re-timed.
  std::vector<double> xs, ys;
  for (const auto& n : f.result.line) {
    const double w = std::max(0.0, 1 - std::abs(n.y - 49) / 8);
    xs.push_back(n.x + w * (1.5 - n.x));
    ys.push_back(n.y);
  }
  std::vector<double> v_in;
  const std::vector<double> t = time_line(f.course, xs, ys, &v_in);
  ASSERT_FALSE(t.empty());
  std::vector<model::SkiNode> line;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double v_out = i == 0 ? 0 : i + 1 == xs.size() ? v_in[i] : 0;
    line.push_back({xs[i], ys[i], t[i], v_out, 0, 0, v_in[i]});
  }
  // The turn factor is 1 for these turns (under 60 deg), so each node leaves at its arrival speed.
  for (std::size_t i = 1; i + 1 < line.size(); ++i) line[i].v_mps = v_in[i];
  const model::SkiRun run = analyse_run(f.course, f.result, sample(f.course, line, 10));
  ASSERT_EQ(run.missed_gates, std::vector<int>{3});
  ASSERT_EQ(run.gates.size(), 5u);
  EXPECT_FALSE(run.gates[2].passed);
  EXPECT_NEAR(run.gates[2].pole_distance_m, -2.0, 0.2);
  for (int g : {0, 1, 3, 4}) EXPECT_TRUE(run.gates[static_cast<std::size_t>(g)].passed);
  // Still timed at every gate after the miss: its own line's times.
  for (const auto& g : run.gates) {
    std::size_t k = 0;
    while (std::abs(line[k].y - f.course.gates[static_cast<std::size_t>(g.gate - 1)].y_m) > 1e-9)
      ++k;
    EXPECT_NEAR(g.t_s, line[k].t_s, 0.05) << "gate " << g.gate;
  }
  // Skied as the model skis its own line: the time lost is the line's, not the skiing's.
  EXPECT_NEAR(*run.execution_s, 0, 0.05);
  EXPECT_NEAR(*run.model_time_s, t.back(), 0.05);
}

// The gate decision at its tolerance, on both sides of each of its limits: a crossing exactly
// 0.5 m inside the pole passes, one a hair (one ulp) farther in is missed; at the far end of
// the gate line, exactly 0.5 m beyond passes and a hair more is missed. The values are exact in
// binary, so the comparison itself (not rounding) decides; 0.5 m is written here, not taken from
// kGateToleranceM.
TEST(Runs, GateDecisionAtTheToleranceOnBothSides) {
  constexpr double kTol = 0.5;
  ASSERT_EQ(kGateToleranceM, kTol);
  auto below = [](double v) { return std::nextafter(v, -1e9); };
  auto above = [](double v) { return std::nextafter(v, 1e9); };
  // Right pass: pole at x = 3.5, gate line to its right up to 10.5.
  const model::SkiGate right{
      .x = 3.5, .y = 20, .pass = model::SkiGatePass::kRight, .line_x_min = 3.5, .line_x_max = 10.5};
  EXPECT_TRUE(gate_passed(right, 3.5 - kTol));
  EXPECT_FALSE(gate_passed(right, below(3.5 - kTol)));
  EXPECT_TRUE(gate_passed(right, 10.5 + kTol));
  EXPECT_FALSE(gate_passed(right, above(10.5 + kTol)));
  EXPECT_TRUE(gate_passed(right, 7));
  // Left pass: pole at x = -2, gate line to its left down to -9.
  const model::SkiGate left{
      .x = -2, .y = 20, .pass = model::SkiGatePass::kLeft, .line_x_min = -9, .line_x_max = -2};
  EXPECT_TRUE(gate_passed(left, -2 + kTol));
  EXPECT_FALSE(gate_passed(left, above(-2 + kTol)));
  EXPECT_TRUE(gate_passed(left, -9 - kTol));
  EXPECT_FALSE(gate_passed(left, below(-9 - kTol)));
  EXPECT_TRUE(gate_passed(left, -5));
  // Through: within the tolerance of the gate's x either way.
  // (At x = 0, so that one ulp past the tolerance stays one ulp past it in x - 0.)
  const model::SkiGate through{
      .x = 0, .y = 20, .pass = model::SkiGatePass::kThrough, .line_x_min = 0, .line_x_max = 0};
  for (const double sign : {-1.0, 1.0}) {
    EXPECT_TRUE(gate_passed(through, sign * kTol));
    EXPECT_FALSE(gate_passed(through, sign < 0 ? below(-kTol) : above(kTol)));
  }
}

/** The optimal line widened by `widen` (x scaled about the fall line through the start, so
 *  every gate is passed farther out on its passing side), timed here from rest by chaining the
 *  closed-form segments with no turn loss: the fixture's penalty lets a node turn up to 60 deg
 *  freely, which every node of this line does (asserted). Independent of the DP and of the run
 *  analysis, which re-time lines with simulate_line. */
std::vector<model::SkiNode> widened_line(const ski::Course& c,
                                         const std::vector<model::SkiNode>& opt, double widen) {
  std::vector<model::SkiNode> line;
  for (const auto& n : opt) line.push_back({n.x * widen, n.y, 0, 0, 0, 0, 0});
  const double g_sin = c.skier.g_mps2 * std::sin(c.slope_deg * M_PI / 180);
  const double g_mu = c.skier.g_mps2 * c.skier.mu * std::cos(c.slope_deg * M_PI / 180);
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    auto& a = line[i];
    auto& b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
    if (i > 0) {
      const double px = a.x - line[i - 1].x, py = a.y - line[i - 1].y;
      EXPECT_GT((px * dx + py * dy) / (std::hypot(px, py) * l), c.penalty.upper) << "node " << i;
    }
    const ski::SegmentResult r =
        ski::simulate_closed(l, g_sin * dy / l - g_mu, c.skier.k_per_m, a.v_mps);
    EXPECT_TRUE(r.feasible);
    b.t_s = a.t_s + r.t_s;
    b.v_in_mps = b.v_mps = r.v1_mps;
  }
  return line;
}

// The issue's oracle: a run whose true split is known. The athlete skis a wider line than the
// optimal one (its time lost to the line is that line's own time minus the optimal line's,
// computed independently) 3% slower than the model skis it (time lost to the skiing: 3% of that
// line's time), recorded at 10 Hz. The split has one known bias, bounded here: the +-0.25 s
// smoothing rounds the sharp corners the model's polyline has at the gates (by up to 0.24 m on
// this line; a skier's real path has no corners), a slightly shorter line for the model, so up
// to 0.08 s (noise-free) or 0.12 s (0.1 m noise) moves from the line to the skiing, never back.
TEST(Runs, WiderLineSkiedSlowerSplitsIntoTheKnownLineAndSkiingLosses) {
  const auto& f = fixture();
  const auto line = widened_line(f.course, f.result.line, 1.25);
  const double t_line = line.back().t_s, t_opt = *f.result.time_s;
  // The engine's re-timing of the same line agrees with the independent one.
  std::vector<double> xs, ys;
  for (const auto& n : line) xs.push_back(n.x), ys.push_back(n.y);
  EXPECT_NEAR(time_line(f.course, xs, ys, nullptr).back(), t_line, 1e-9);
  const double lost_to_line = t_line - t_opt, lost_to_skiing = 0.03 * t_line;
  ASSERT_GT(lost_to_line, 0.15);  // both parts large against the tolerances below
  ASSERT_GT(lost_to_skiing, 0.3);
  constexpr double kCornerBiasS = 0.13;
  for (const double noise_m : {0.0, 0.1}) {
    SCOPED_TRACE("noise " + std::to_string(noise_m) + " m");
    const model::SkiRun run =
        analyse_run(f.course, f.result, sample(f.course, line, 10, 0, t_line, 1.03, noise_m, 11));
    EXPECT_TRUE(run.missed_gates.empty());
    EXPECT_NEAR(run.time_s, 1.03 * t_line, 0.05);
    ASSERT_TRUE(run.line_s && run.execution_s);
    EXPECT_GT(*run.line_s, lost_to_line - kCornerBiasS);
    EXPECT_LT(*run.line_s, lost_to_line + 0.02);
    EXPECT_GT(*run.execution_s, lost_to_skiing - 0.02);
    EXPECT_LT(*run.execution_s, lost_to_skiing + kCornerBiasS);
    for (const auto& g : run.gates) {
      std::size_t k = 0;
      while (std::abs(line[k].y - f.course.gates[static_cast<std::size_t>(g.gate - 1)].y_m) > 1e-9)
        ++k;
      EXPECT_NEAR(g.t_s, 1.03 * line[k].t_s, 0.05) << "gate " << g.gate;
    }
  }
  // Skied exactly as the model skis it: the loss is the line's (less the corner bias).
  const model::SkiRun exact = analyse_run(f.course, f.result, sample(f.course, line, 10));
  EXPECT_GT(*exact.line_s, lost_to_line - kCornerBiasS);
  EXPECT_LT(*exact.line_s, lost_to_line + 0.02);
  EXPECT_GT(*exact.execution_s, -0.02);
  EXPECT_LT(*exact.execution_s, kCornerBiasS);
}

// The re-timed line keeps to the gate lines, as the optimiser's mesh does: the band around a
// noisy run's line must not let the model cut inside a pole and "beat" the optimal line.
TEST(Runs, ReTimedLineNeverCutsInsideAPole) {
  const auto& f = fixture();
  for (const unsigned seed : {3u, 4u, 5u}) {
    const model::SkiRun run =
        analyse_run(f.course, f.result, sample(f.course, f.result.line, 10, 0, 0, 1, 0.3, seed));
    ASSERT_TRUE(run.line_s);
    EXPECT_TRUE(run.missed_gates.empty()) << "seed " << seed;
    EXPECT_GT(run.line_band_m, 0.3) << "seed " << seed;  // the band reaches past the poles
    EXPECT_GT(*run.line_s, -0.02) << "seed " << seed;
    EXPECT_LT(*run.line_s, 0.1) << "seed " << seed;
  }
}

// Apex, radius, pole distance, speed and path length against a path known in closed form: the
// run follows x = A cos(pi (y - 20 - d) / 20) at 10 m/s down the fall line, so each turn's apex
// lies d below its gate with radius 1 / (A (pi / 20)^2), and every quantity is computed here
// from the formula, not from the analysis' polyline.
TEST(Runs, ApexRadiusAndPathOfAKnownCurve) {
  constexpr double kA = 4, kD = 2, kK = M_PI / 20, kVy = 10;
  const ski::Course c = course_from(R"("name": "cosine", "slope_deg": 15,
    "corridor": {"x_min": -15, "x_max": 15}, "start": {"x": 0, "y": 0},
    "gates": [{"x": 3, "y": 20, "pass": "right", "width": 8}, {"x": -3, "y": 40, "pass": "left", "width": 8},
              {"x": 3, "y": 60, "pass": "right", "width": 8}, {"x": -3, "y": 80, "pass": "left", "width": 8}],
    "finish": {"x_min": -8, "x_max": 8, "y": 100}, "skier": {"mu": 0.05, "k": 0.003},
    "mesh": {"columns": 17, "rows_between": 3})");
  ski::SolveOptions o;
  o.backend = model::Backend::kSerial;
  o.progress = false;
  const model::SkiResult opt = ski::solve_course(c, o);
  ASSERT_TRUE(opt.time_s);
  auto x_of = [&](double y) { return kA * std::cos(kK * (y - 20 - kD)); };
  auto slope_of = [&](double y) { return -kA * kK * std::sin(kK * (y - 20 - kD)); };
  RunTrack run;
  run.source = "cosine.csv";
  run.name = "cosine";
  for (int i = -20; i <= 240; ++i) {  // 20 Hz from y = -10 m to y = 120 m
    const double t = i / 20.0, y = kVy * t;
    run.fixes.push_back({t + 1, x_of(y), y, i + 30});
  }
  // Arc length of the curve from y0 to y1 by Simpson's rule, and the y at arc length s from
  // y0 (bisection).
  auto arc = [&](double y0, double y1) {
    constexpr int kN = 2000;
    double sum = 0;
    for (int n = 0; n <= kN; ++n) {
      const double y = y0 + (y1 - y0) * n / kN;
      sum += (n == 0 || n == kN ? 1 : n % 2 ? 4 : 2) * std::hypot(1.0, slope_of(y));
    }
    return sum * (y1 - y0) / (3 * kN);
  };
  auto y_at_arc = [&](double y0, double s) {
    double lo = y0 - std::abs(s) - 1, hi = y0 + std::abs(s) + 1;
    for (int n = 0; n < 60; ++n) {
      const double mid = 0.5 * (lo + hi);
      (arc(y0, mid) < s ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const model::SkiRun r = analyse_run(c, opt, run);
  EXPECT_NEAR(r.time_s, 100 / kVy, 0.01);
  ASSERT_EQ(r.gates.size(), 4u);
  for (const auto& g : r.gates) {
    SCOPED_TRACE("gate " + std::to_string(g.gate));
    const double gy = 20.0 * g.gate, pole = g.gate % 2 ? 3.0 : -3.0;
    EXPECT_TRUE(g.passed);
    EXPECT_NEAR(g.t_s, gy / kVy, 0.01);
    EXPECT_NEAR(g.pole_distance_m, std::abs(x_of(gy) - pole), 0.02);
    // Speed as documented: the path length in the second around the crossing.
    EXPECT_NEAR(g.speed_mps, arc(gy - kVy / 2, gy + kVy / 2), 0.02);
    ASSERT_TRUE(g.apex_offset_m && g.apex_radius_m);
    EXPECT_NEAR(*g.apex_offset_m, kD, 0.15);
    // Radius as documented: the circle through the curve's points 3 m of arc either side of
    // the apex (4% above the osculating circle's 1 / (A k^2) = 10.13 m on this curve).
    const double ya = gy + kD, y0 = y_at_arc(ya, -3), y1 = y_at_arc(ya, 3);
    const double ax = x_of(y0), bx = x_of(ya), cx = x_of(y1);
    const double area2 = std::abs((bx - ax) * (y1 - y0) - (ya - y0) * (cx - ax));
    const double menger = std::hypot(bx - ax, ya - y0) * std::hypot(cx - bx, y1 - ya) *
                          std::hypot(cx - ax, y1 - y0) / (2 * area2);
    EXPECT_NEAR(*g.apex_radius_m, menger, 0.05);
    EXPECT_NEAR(*g.apex_radius_m, 1 / (kA * kK * kK), 0.05 / (kA * kK * kK));
  }
  // Path length per sector.
  ASSERT_EQ(r.sectors.size(), 5u);
  for (const auto& s : r.sectors) {
    const double y0 = 20.0 * (s.sector - 1), y1 = 20.0 * s.sector;
    EXPECT_NEAR(s.path_length_m, arc(y0, y1), 0.02) << "sector " << s.sector;
  }
  EXPECT_NEAR(r.path_length_m, arc(0, 100), 0.05);
}

TEST(Runs, GpxSegmentsAndCsvGiveTheSameRun) {
  const auto& f = fixture();
  const RunTrack base = sample(f.course, f.result.line, 10);
  const RunTrack one = parse_gpx_run(gpx_of(base, 1), "one.gpx", f.course);
  const RunTrack three = parse_gpx_run(gpx_of(base, 3), "three.gpx", f.course);
  const RunTrack csv = parse_csv_run(csv_of(base), "run.csv");
  EXPECT_EQ(one.name, "Run A");
  EXPECT_EQ(one.athlete, "Ada");
  ASSERT_EQ(one.fixes.size(), base.fixes.size());
  ASSERT_EQ(three.fixes.size(), base.fixes.size());
  for (std::size_t i = 0; i < base.fixes.size(); ++i) {
    EXPECT_NEAR(one.fixes[i].x_m, base.fixes[i].x_m, 1e-3);
    EXPECT_NEAR(one.fixes[i].y_m, base.fixes[i].y_m, 1e-3);
    EXPECT_NEAR(one.fixes[i].t_s, base.fixes[i].t_s, 1e-6);
  }
  const double t1 = analyse_run(f.course, f.result, one).time_s;
  EXPECT_DOUBLE_EQ(analyse_run(f.course, f.result, three).time_s, t1);
  EXPECT_NEAR(analyse_run(f.course, f.result, csv).time_s, t1, 1e-4);
}

TEST(Runs, NoisyGpxStillMatchesTheLine) {
  const auto& f = fixture();
  const RunTrack noisy = sample(f.course, f.result.line, 10, 0, 0, 1, 0.3, 7);
  const model::SkiRun run =
      analyse_run(f.course, f.result, parse_gpx_run(gpx_of(noisy), "noisy.gpx", f.course));
  EXPECT_NEAR(run.time_s, *f.result.time_s, 0.1);
  for (const auto& g : run.gates) EXPECT_NEAR(g.delta_s, 0, 0.1) << "gate " << g.gate;
  for (const auto& g : run.gates) {
    EXPECT_NEAR(g.speed_mps, f.result.splits[static_cast<std::size_t>(g.gate - 1)].v_mps, 0.6)
        << "gate " << g.gate;
  }
}

TEST(Runs, GpxDefectsAreClearErrors) {
  const auto& f = fixture();
  const RunTrack base = sample(f.course, f.result.line, 10);
  expect_error([&] { parse_gpx_run(gpx_of(base, 1, false), "notime.gpx", f.course); },
               "notime.gpx:6: no <time>");
  std::string text = gpx_of(base);
  // The fix at 1.1 s (line 6 + 11) stamped 0.9 s: before the previous one at 1.0 s.
  text.replace(text.find("10:00:01.100"), 12, "10:00:00.900");
  expect_error([&] { parse_gpx_run(text, "back.gpx", f.course); },
               "back.gpx:17: time goes backward");
  expect_error(
      [&] {
        parse_gpx_run("<?xml version=\"1.0\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\"/>",
                      "run.gpx", f.course);
      },
      "run.gpx:2: this is KML");
  expect_error([&] { parse_gpx_run("<gpx><trk><trkseg><trkpt lat=", "bad.gpx", f.course); },
               "bad.gpx:1: not well-formed XML");
  ski::Course far = f.course;
  far.geo->lat_deg += 0.1;  // 11 km north
  expect_error([&] { parse_gpx_run(gpx_of(base), "far.gpx", far); }, "not on this course");
  ski::Course flat = f.course;
  flat.geo.reset();
  expect_error([&] { parse_gpx_run(gpx_of(base), "x.gpx", flat); }, "needs the course placed");
  // A track that stays above the start (the skier never set off).
  RunTrack above = base;
  for (auto& fx : above.fixes) fx.y_m = -20 + 0.01 * fx.t_s;
  expect_error([&] { analyse_run(f.course, f.result, above); }, "never reaches the course");
  RunTrack short_run = base;
  short_run.fixes.resize(base.fixes.size() / 2);
  expect_error([&] { analyse_run(f.course, f.result, short_run); }, "never crosses the finish");
  // The same path skied from the finish up to the start (a lift ride, or a track reversed).
  RunTrack uphill = base;
  for (std::size_t i = 0; i < base.fixes.size(); ++i) {
    uphill.fixes[i].x_m = base.fixes[base.fixes.size() - 1 - i].x_m;
    uphill.fixes[i].y_m = base.fixes[base.fixes.size() - 1 - i].y_m;
  }
  expect_error([&] { analyse_run(f.course, f.result, uphill); }, "the track goes uphill: from y");
  try {  // a track that stops half-way down is not named as uphill
    (void)analyse_run(f.course, f.result, short_run);
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("uphill"), std::string::npos) << e.what();
  }
  expect_error([&] { parse_csv_run("t,x,y\n0,0,0\n", "h.csv"); }, "h.csv:1: expected the header");
  expect_error([&] { parse_csv_run("t_s,x_m,y_m\n0,0,0\n1,2\n", "r.csv"); }, "r.csv:3: expected 3");
  expect_error([&] { parse_csv_run("t_s,x_m,y_m\n1,0,0\n0.5,0,1\n", "b.csv"); },
               "b.csv:3: time goes backward");
  std::string huge = "t_s,x_m,y_m\n";
  huge.reserve(12 * kMaxRunFixes);
  for (std::size_t i = 0; i <= kMaxRunFixes; ++i) huge += "0,0,0\n";
  expect_error([&] { parse_csv_run(huge, "huge.csv"); }, "the limit for one run");
}

TEST(Runs, GeoFrameAgreesWithGeodesics) {
  // Independent oracle: WGS84 geodesics (GeographicLib::Geodesic) from the origin.
  ski::GeoFrame g;  // at sea level, where geodesics on the ellipsoid are horizontal distances
  g.lat_deg = 47.1;
  g.lon_deg = 11.3;
  g.alt_m = 0;
  g.bearing_deg = 200;
  const ski::CourseProjection p(g, 15);
  const auto& geod = GeographicLib::Geodesic::WGS84();
  double lat, lon, alt, s12, azi1, azi2;
  p.to_geo(0, 100, lat, lon, alt);
  geod.Inverse(g.lat_deg, g.lon_deg, lat, lon, s12, azi1, azi2);
  EXPECT_NEAR(s12, 100 * std::cos(15 * M_PI / 180), 0.01);  // horizontal = y cos(slope)
  EXPECT_NEAR(azi1 < 0 ? azi1 + 360 : azi1, 200, 0.01);
  EXPECT_NEAR(alt, -100 * std::sin(15 * M_PI / 180), 0.01);
  p.to_geo(10, 0, lat, lon, alt);
  geod.Inverse(g.lat_deg, g.lon_deg, lat, lon, s12, azi1, azi2);
  EXPECT_NEAR(s12, 10, 0.001);
  EXPECT_NEAR(azi1 < 0 ? azi1 + 360 : azi1, 290, 0.01);  // +x: bearing + 90
  const ski::CoursePoint back = p.to_course(lat, lon, alt);
  EXPECT_NEAR(back.x_m, 10, 1e-6);
  EXPECT_NEAR(back.y_m, 0, 1e-6);
}

TEST(Runs, SurveyedGatesFitTheFrameAndSlope) {
  ski::GeoFrame truth;
  truth.lat_deg = 46.5;
  truth.lon_deg = 7.9;
  truth.alt_m = 2000;
  truth.bearing_deg = 135;
  const double slope = 18;
  const ski::CourseProjection p(truth, slope);
  const double gx[] = {3, -2, 4}, gy[] = {20, 40, 60};
  auto point = [&](double x, double y, double dz) {
    double lat, lon, alt;
    p.to_geo(x, y, lat, lon, alt);
    std::ostringstream o;
    o.precision(12);
    o << "\"lat\": " << lat << ", \"lon\": " << lon << ", \"alt\": " << alt + dz;
    return o.str();
  };
  auto course_text = [&](double dz) {
    std::string s = "\"corridor\": {\"x_min\": -15, \"x_max\": 15}, \"start\": {" + point(0, 0, 0) +
                    "}, \"gates\": [";
    for (int i = 0; i < 3; ++i) {
      s += std::string(i ? ", " : "") + "{" + point(gx[i], gy[i], i == 1 ? dz : 0) +
           ", \"pass\": \"" + (i == 1 ? "left" : "right") + "\"}";
    }
    return s + "], \"finish\": {" + point(0, 80, 0) + ", \"width\": 10}";
  };
  const ski::Course c = course_from(course_text(0));
  ASSERT_TRUE(c.geo && c.geo->fitted);
  EXPECT_NEAR(c.slope_deg, slope, 1e-6);
  EXPECT_NEAR(c.geo->bearing_deg, 135, 1e-4);  // start and finish both on x = 0
  ASSERT_EQ(c.gates.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.gates[static_cast<std::size_t>(i)].x_m, gx[i], 1e-3);
    EXPECT_NEAR(c.gates[static_cast<std::size_t>(i)].y_m, gy[i], 1e-3);
  }
  EXPECT_NEAR(c.finish_y_m, 80, 1e-3);
  EXPECT_NEAR(c.finish_x_max_m - c.finish_x_min_m, 10, 1e-9);
  EXPECT_LT(*c.geo->residual_rms_m, 1e-3);
  // One gate surveyed 0.5 m high: the plane fit shows it in that point's residual.
  const ski::Course off = course_from(course_text(0.5));
  ASSERT_EQ(off.geo->residuals_m.size(), 5u);
  EXPECT_GT(off.geo->residuals_m[2], 0.3);
  EXPECT_GT(*off.geo->residual_rms_m, 0.1);
  for (std::size_t i : {0u, 1u, 3u, 4u}) EXPECT_LT(std::abs(off.geo->residuals_m[i]), 0.3);
  // Without altitudes the slope must be given, and the bearing runs start -> finish.
  expect_error(
      [&] {
        course_from(
            "\"corridor\": {\"x_min\": -15, \"x_max\": 15}, \"start\": "
            "{\"lat\": 46.5, \"lon\": 7.9}, \"finish\": {\"lat\": 46.499, "
            "\"lon\": 7.9}");
      },
      "slope_deg is needed");
}

TEST(Runs, SeveralRunsRankedWithBestSectorsAndTheIdealRun) {
  const auto& f = fixture();
  model::SkiResult r = f.result;
  const double s2a = sector_start(r, 2), s2b = sector_start(r, 3);
  const double s5a = sector_start(r, 5), s5b = sector_start(r, 6);
  r.runs.push_back(analyse_run(f.course, r, sample(f.course, r.line, 10, s2a, s2b, 1.3)));
  r.runs.back().name = "slow in 2";
  r.runs.push_back(analyse_run(f.course, r, sample(f.course, r.line, 10, s5a, s5b, 1.1)));
  r.runs.back().name = "slow in 5";
  compare_runs(r);
  EXPECT_EQ(r.runs[0].rank, 2);  // loses 0.3 x sector 2
  EXPECT_EQ(r.runs[1].rank, 1);
  ASSERT_TRUE(r.ideal_run);
  // Each run is best where the other was slowed; the ideal run is the optimal time.
  EXPECT_TRUE(r.runs[1].sectors[1].best);
  EXPECT_TRUE(r.runs[0].sectors[4].best);
  EXPECT_EQ(r.ideal_run->sectors[1].run, "slow in 5");
  EXPECT_EQ(r.ideal_run->sectors[4].run, "slow in 2");
  EXPECT_NEAR(r.ideal_run->time_s, *r.time_s, 0.06);
  EXPECT_LT(r.ideal_run->time_s, std::min(r.runs[0].time_s, r.runs[1].time_s) - 0.1);
  // A run that missed a gate ranks after the clean runs, however fast.
  r.runs[1].missed_gates = {2};
  compare_runs(r);
  EXPECT_EQ(r.runs[0].rank, 1);
  EXPECT_EQ(r.runs[1].rank, 2);
}

/** A skier with mu 0.08 and k 0.006 (the fixture course's differ) on the fixture's optimal line:
 *  the course, that skier and the line as that skier skis it. */
struct FitCase {
  ski::Course athlete;
  std::vector<model::SkiNode> line;
};
FitCase fit_case() {
  const auto& f = fixture();
  FitCase c{f.course, {}};
  c.athlete.skier.mu = 0.08;
  c.athlete.skier.k_per_m = 0.006;
  std::vector<double> xs, ys, v_in;
  for (const auto& n : f.result.line) {
    xs.push_back(n.x);
    ys.push_back(n.y);
  }
  const auto t = time_line(c.athlete, xs, ys, &v_in);
  for (std::size_t i = 0; i < t.size(); ++i)
    c.line.push_back({xs[i], ys[i], t[i], v_in[i], 0, 0, v_in[i]});
  if (!c.line.empty()) c.line.front().v_mps = 0;
  return c;
}

TEST(Runs, FitSkierRecoversFrictionAndDrag) {
  const auto& f = fixture();
  const FitCase c = fit_case();
  ASSERT_FALSE(c.line.empty());
  const ski::Course& athlete = c.athlete;
  const std::vector<model::SkiNode>& line = c.line;
  const model::SkiRun run = analyse_run(f.course, f.result, sample(athlete, line, 10));
  ski::SolveOptions so;
  so.backend = model::Backend::kSerial;
  const model::SkiRunFit fit = fit_run_skier(f.course, run, so);
  EXPECT_NEAR(fit.mu, 0.08, 0.005);
  EXPECT_NEAR(fit.k, 0.006, 0.0008);
  EXPECT_LT(fit.residual_mps, 0.15);
  ASSERT_TRUE(fit.optimal_time_s && fit.model_time_s);
  EXPECT_GT(*fit.optimal_time_s, *f.result.time_s);  // more friction and drag: slower
  EXPECT_NEAR(*fit.model_time_s, run.time_s, 0.1);   // the fitted skier skis the run's time
  EXPECT_TRUE(fit.fitted);  // credible: residual under 1 m/s, neither parameter at a bound
  EXPECT_EQ(fit.not_credible, "");
}

// The issue's case: 0.5 m of Gaussian noise on the same run. The fit is not credible (its
// residual, or a parameter at a bound); the course's mu and k are kept, marked as not fitted,
// and nothing is solved for them.
TEST(Runs, FitSkierOnANoisyRunIsNotCredible) {
  const auto& f = fixture();
  const FitCase c = fit_case();
  ASSERT_FALSE(c.line.empty());
  const ski::Course& athlete = c.athlete;
  const std::vector<model::SkiNode>& line = c.line;
  const model::SkiRun run =
      analyse_run(f.course, f.result, sample(athlete, line, 10, 0, 0, 1, 0.5, 7));
  ski::SolveOptions so;
  so.backend = model::Backend::kSerial;
  const model::SkiRunFit fit = fit_run_skier(f.course, run, so);
  EXPECT_FALSE(fit.fitted);
  EXPECT_NE(fit.not_credible, "");
  const bool residual = fit.residual_mps > kMaxFitResidualMps;
  EXPECT_TRUE(residual || fit.not_credible.find("bound") != std::string::npos) << fit.not_credible;
  EXPECT_EQ(fit.mu, f.course.skier.mu);
  EXPECT_EQ(fit.k, f.course.skier.k_per_m);
  EXPECT_FALSE(fit.optimal_time_s);
  EXPECT_TRUE(fit.line.empty());
}

}  // namespace
}  // namespace optiline::coach
