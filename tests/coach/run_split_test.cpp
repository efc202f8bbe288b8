// The line / skiing split of an athlete's run on runs made independently of the engine: the
// optimal line's motion integrated here at 1 kHz (RK4 on dv/dt = g sin(a) cos(b) - g mu cos(a)
// - k v^2 along each straight segment, leaving each node at the speed the line gives there),
// preceded by a 2 s standing start, then sampled at 10 Hz off the 1 kHz grid. None of the
// analysis' smoothing, crossings, closed-form segments or simulate_line is used to make them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "../ski/ski_test_support.hpp"
#include "coach/run_analysis.hpp"
#include "coach/run_timing.hpp"
#include "coach/run_track.hpp"
#include "core/errors.hpp"
#include "ski/optimizer.hpp"

namespace optiline::coach {
namespace {

using ski::test::course_from;

// Seven gates on an 18 deg slope, mu 0.05, k 0.003, the physical (carve) turn model. The line
// leaves the start across the fall line, towards gate 1 at x = 6.
const char* kSevenGates = R"("name": "seven gates", "slope_deg": 18,
  "corridor": {"x_min": -15, "x_max": 15}, "start": {"x": 0, "y": 0},
  "gates": [{"x": 6, "y": 14, "pass": "right", "width": 8}, {"x": -3, "y": 30, "pass": "left", "width": 8},
            {"x": 3.5, "y": 47, "pass": "right", "width": 8}, {"x": -2.5, "y": 64, "pass": "left", "width": 8},
            {"x": 4, "y": 81, "pass": "right", "width": 8}, {"x": -3, "y": 99, "pass": "left", "width": 8},
            {"x": 1, "y": 115, "pass": "right", "width": 8}],
  "finish": {"x_min": -6, "x_max": 6, "y": 130}, "skier": {"mu": 0.05, "k": 0.003},
  "turn": {"model": "carve"}, "mesh": {"columns": 25, "rows_between": 3})";

// Eight gates, wider offsets, 15 deg.
const char* kEightGates = R"("name": "eight gates", "slope_deg": 15,
  "corridor": {"x_min": -15, "x_max": 15}, "start": {"x": 0, "y": 0},
  "gates": [{"x": 3, "y": 15, "pass": "right", "width": 8}, {"x": -4, "y": 31, "pass": "left", "width": 8},
            {"x": 4, "y": 47, "pass": "right", "width": 8}, {"x": -4, "y": 63, "pass": "left", "width": 8},
            {"x": 3, "y": 79, "pass": "right", "width": 8}, {"x": -4, "y": 95, "pass": "left", "width": 8},
            {"x": 4, "y": 111, "pass": "right", "width": 8}, {"x": -2, "y": 127, "pass": "left", "width": 8}],
  "finish": {"x_min": -6, "x_max": 6, "y": 142}, "skier": {"mu": 0.05, "k": 0.003},
  "turn": {"model": "carve"}, "mesh": {"columns": 25, "rows_between": 3})";

struct Solved {
  ski::Course course;
  model::SkiResult result;
};

const Solved& solved(const char* body) {
  static std::vector<std::pair<const char*, Solved>> cache;
  for (const auto& [b, s] : cache)
    if (b == body) return s;
  Solved s{course_from(body), {}};
  ski::SolveOptions o;
  o.backend = model::Backend::kSerial;
  o.progress = false;
  s.result = ski::solve_course(s.course, o);
  cache.emplace_back(body, std::move(s));
  return cache.back().second;
}

/** The line's motion at 1 kHz: position at t = i ms since the start, up to the finish. */
struct Motion {
  std::vector<double> x, y;  ///< at t = i ms, and last at finish_s
  double finish_s = 0;       ///< time the finish node is reached, s
  double vx = 0, vy = 0;     ///< velocity there, m/s
};

Motion integrate(const ski::Course& c, const std::vector<model::SkiNode>& line) {
  constexpr double kDt = 1e-3;
  const double alpha = c.slope_deg * M_PI / 180;
  const double g_sin = c.skier.g_mps2 * std::sin(alpha);
  const double g_mu = c.skier.g_mps2 * c.skier.mu * std::cos(alpha);
  const double k = c.skier.k_per_m;
  Motion m;
  std::size_t seg = 0;
  double s = 0, v = line.front().v_mps, t = 0;
  double next_sample = 0;
  auto acc_of = [&](std::size_t i) {
    const auto& a = line[i];
    const auto& b = line[i + 1];
    return g_sin * (b.y - a.y) / std::hypot(b.x - a.x, b.y - a.y) - g_mu;
  };
  // One RK4 step of h on (s, v).
  auto rk4 = [&](double acc, double s0, double v0, double h, double& s1, double& v1) {
    auto f = [&](double vv) { return acc - k * vv * vv; };
    const double k1v = f(v0), k1s = v0;
    const double k2v = f(v0 + 0.5 * h * k1v), k2s = v0 + 0.5 * h * k1v;
    const double k3v = f(v0 + 0.5 * h * k2v), k3s = v0 + 0.5 * h * k2v;
    const double k4v = f(v0 + h * k3v), k4s = v0 + h * k3v;
    v1 = v0 + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    s1 = s0 + h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
  };
  while (seg + 1 < line.size()) {
    const auto& a = line[seg];
    const auto& b = line[seg + 1];
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    if (t >= next_sample - 1e-12) {
      m.x.push_back(a.x + (b.x - a.x) * s / l);
      m.y.push_back(a.y + (b.y - a.y) * s / l);
      next_sample += kDt;
    }
    const double h = next_sample - t;
    double s1, v1;
    rk4(acc_of(seg), s, v, h, s1, v1);
    if (s1 < l) {
      s = s1, v = v1, t += h;
      continue;
    }
    // Reaches node b within this step: the step length that lands on it, by bisection.
    double lo = 0, hi = h;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      rk4(acc_of(seg), s, v, mid, s1, v1);
      (s1 < l ? lo : hi) = mid;
    }
    rk4(acc_of(seg), s, v, hi, s1, v1);
    t += hi;
    // The turn at b keeps the share of the speed the line's own node keeps.
    v = b.v_in_mps > 0 ? v1 * b.v_mps / b.v_in_mps : v1;
    s = 0;
    ++seg;
  }
  m.finish_s = t;
  m.x.push_back(line.back().x);
  m.y.push_back(line.back().y);
  const auto& a = line[line.size() - 2];
  const auto& b = line.back();
  const double l = std::hypot(b.x - a.x, b.y - a.y);
  m.vx = v * (b.x - a.x) / l, m.vy = v * (b.y - a.y) / l;
  return m;
}

/** How a run is recorded from a motion. */
struct Recording {
  double t_a = 0, t_b = 0, slow = 1;  ///< the motion's [t_a, t_b] skied `slow` times as long
  double noise_m = 0;                 ///< Gaussian noise per axis, m
  unsigned seed = 1;
};

/** A 10 Hz run: 2 s standing at the start, the motion (starting 0.037 s after a fix, so the
 *  start falls between fixes), 1 s on past the finish at the finish speed. */
RunTrack record(const Motion& m, const Recording& r) {
  constexpr double kStand = 2.037, kHz = 10;
  RunTrack run;
  run.source = "recorded.csv";
  run.format = "csv";
  run.name = "recorded";
  std::mt19937 rng(r.seed);
  std::normal_distribution<double> n01(0, 1);
  const double stretch = (r.slow - 1) * (r.t_b - r.t_a);
  const std::size_t n = m.x.size();
  for (int i = 0; i / kHz <= kStand + m.finish_s + stretch + 1; ++i) {
    const double tau = i / kHz - kStand;  // run time since the motion began
    double t = tau;
    if (tau > r.t_a)
      t = tau <= r.t_a + r.slow * (r.t_b - r.t_a) ? r.t_a + (tau - r.t_a) / r.slow : tau - stretch;
    double x, y;
    if (t <= 0) {
      x = m.x.front(), y = m.y.front();
    } else if (t >= m.finish_s) {
      x = m.x.back() + m.vx * (t - m.finish_s), y = m.y.back() + m.vy * (t - m.finish_s);
    } else {
      // Between the samples at j ms and the next one (at j + 1 ms, or the finish).
      const auto j = std::min(static_cast<std::size_t>(t / 1e-3), n - 2);
      const double tj = static_cast<double>(j) * 1e-3;
      const double w = (t - tj) / (std::min(tj + 1e-3, m.finish_s) - tj);
      x = m.x[j] + w * (m.x[j + 1] - m.x[j]);
      y = m.y[j] + w * (m.y[j + 1] - m.y[j]);
    }
    run.fixes.push_back({i / kHz, x + r.noise_m * n01(rng), y + r.noise_m * n01(rng), i + 2});
  }
  return run;
}

using ski::test::sector_start;

constexpr double kTargetS = 0.03;

// A run on the optimal line, accelerating from rest as the model does: timed as the line, and
// neither its line nor its skiing loses time, in the whole run or in any sector.
TEST(RunSplit, PerfectRunLosesNothingOnEitherSide) {
  for (const char* body : {kSevenGates, kEightGates}) {
    const Solved& s = solved(body);
    SCOPED_TRACE(s.course.name);
    ASSERT_TRUE(s.result.time_s);
    const Motion m = integrate(s.course, s.result.line);
    // The integration is independent of the engine, and agrees with it.
    EXPECT_NEAR(m.finish_s, *s.result.time_s, 2e-3);
    const model::SkiRun run = analyse_run(s.course, s.result, record(m, {}));
    EXPECT_TRUE(run.missed_gates.empty());
    EXPECT_NEAR(run.time_s, m.finish_s, kTargetS);
    ASSERT_TRUE(run.line_s && run.execution_s);
    std::printf(
        "%s, perfect run: time %.3f s (motion %.3f, optimal %.3f), line %+.3f s, skiing "
        "%+.3f s\n",
        s.course.name.c_str(), run.time_s, m.finish_s, *s.result.time_s, *run.line_s,
        *run.execution_s);
    EXPECT_NEAR(*run.line_s, 0, kTargetS);
    EXPECT_NEAR(*run.execution_s, 0, kTargetS);
    for (const auto& sec : run.sectors) {
      ASSERT_TRUE(sec.line_s && sec.execution_s);
      EXPECT_NEAR(*sec.line_s, 0, kTargetS) << "sector " << sec.sector;
      EXPECT_NEAR(*sec.execution_s, 0, kTargetS) << "sector " << sec.sector;
    }
  }
}

// The standing start is found within 0.03 s although the line leaves it over 12 deg off the
// fall line (towards gate 1, 6 m across 14 m down): the path to 2 m below the line is longer
// than 2 m.
TEST(RunSplit, StandingStartOnALineAcrossTheFallLine) {
  const Solved& s = solved(kSevenGates);
  const auto& l = s.result.line;
  ASSERT_GT(std::abs(l[1].x - l[0].x) / (l[1].y - l[0].y), std::tan(12 * M_PI / 180));
  const Motion m = integrate(s.course, l);
  const model::SkiRun run = analyse_run(s.course, s.result, record(m, {}));
  // Every gate crossed at the line's own time: the start is not shifted.
  for (const auto& g : run.gates) EXPECT_NEAR(g.delta_s, 0, kTargetS) << "gate " << g.gate;
  EXPECT_NEAR(run.time_s, m.finish_s, kTargetS);
}

// The same line skied 10% slower in one sector: the skiing loses the slow-down there and only
// there, the line loses nothing anywhere.
TEST(RunSplit, SlowedSectorIsSkiingLossInThatSectorOnly) {
  for (const char* body : {kSevenGates, kEightGates}) {
    const Solved& s = solved(body);
    SCOPED_TRACE(s.course.name);
    const Motion m = integrate(s.course, s.result.line);
    const int slowed = 4;
    Recording r;
    r.t_a = sector_start(s.result, slowed);
    r.t_b = sector_start(s.result, slowed + 1);
    r.slow = 1.1;
    const double loss = 0.1 * (r.t_b - r.t_a);
    ASSERT_GT(loss, 0.1);
    const model::SkiRun run = analyse_run(s.course, s.result, record(m, r));
    ASSERT_TRUE(run.line_s && run.execution_s);
    EXPECT_NEAR(*run.line_s, 0, kTargetS);
    EXPECT_NEAR(*run.execution_s, loss, kTargetS);
    const auto& in = run.sectors[slowed - 1];
    std::printf(
        "%s, slowed 10%% in sector %d (%.3f s): skiing there %+.3f s, line there %+.3f s; "
        "run: line %+.3f s, skiing %+.3f s\n",
        s.course.name.c_str(), slowed, loss, in.execution_s.value_or(NAN), in.line_s.value_or(NAN),
        *run.line_s, *run.execution_s);
    for (const auto& sec : run.sectors) {
      ASSERT_TRUE(sec.line_s && sec.execution_s);
      EXPECT_NEAR(*sec.line_s, 0, kTargetS) << "sector " << sec.sector;
      EXPECT_NEAR(*sec.execution_s, sec.sector == slowed ? loss : 0.0, kTargetS)
          << "sector " << sec.sector;
    }
  }
}

/** The optimal line moved towards each gate's passing side by `shift` m at the gate (tapering to
 *  0 at 8 m above and below it), except gate `at` (1-based), crossed `pole_m` from its pole on
 *  the passing side (negative: the wrong side). Nodes keep their speed through the turns (the
 *  integration's turn factor 1). */
std::vector<model::SkiNode> shifted_line(const model::SkiResult& r, double shift, int at = 0,
                                         double pole_m = 0) {
  std::vector<model::SkiNode> line = r.line;
  for (auto& n : line) {
    for (std::size_t g = 0; g < r.course.gates.size(); ++g) {
      const auto& gate = r.course.gates[g];
      const double side = gate.pass == model::SkiGatePass::kRight ? 1 : -1;
      const double w = std::max(0.0, 1 - std::abs(n.y - gate.y) / 8);
      const double to = static_cast<int>(g) + 1 == at ? gate.x + side * pole_m : n.x + side * shift;
      n.x += w * (to - n.x);
    }
    n.v_mps = n.v_in_mps = 1;
  }
  return line;
}

// The track's noise is estimated from the fixes and propagated by resampling: on the perfect
// run with 0.3 m noise, ten seeds, the estimated noise is 0.3 m and each figure's standard
// error matches the scatter of that figure over the seeds (a Monte Carlo of the whole analysis,
// independent of the replicas inside it).
TEST(RunSplit, UncertaintiesMatchTheScatterOverSeeds) {
  const Solved& s = solved(kSevenGates);
  const Motion m = integrate(s.course, s.result.line);
  std::vector<double> time, line, ski;
  double time_sigma = 0, line_sigma = 0, ski_sigma = 0;
  constexpr int kSeeds = 10;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    Recording r;
    r.noise_m = 0.3;
    r.seed = seed;
    const model::SkiRun run = analyse_run(s.course, s.result, record(m, r));
    EXPECT_NEAR(run.noise_m, 0.3, 0.05) << "seed " << seed;
    ASSERT_TRUE(run.time_sigma_s && run.line_sigma_s && run.execution_sigma_s && run.line_s);
    time.push_back(run.time_s);
    line.push_back(*run.line_s);
    ski.push_back(*run.execution_s);
    time_sigma += *run.time_sigma_s / kSeeds;
    line_sigma += *run.line_sigma_s / kSeeds;
    ski_sigma += *run.execution_sigma_s / kSeeds;
    for (const auto& sec : run.sectors) {
      ASSERT_TRUE(sec.t_sigma_s && sec.line_sigma_s && sec.execution_sigma_s);
      EXPECT_GT(*sec.t_sigma_s, 0);
    }
    for (const auto& g : run.gates) EXPECT_GT(g.pole_distance_sigma_m, 0.05) << "gate " << g.gate;
  }
  auto rms_about = [](const std::vector<double>& v, double centre) {
    double s2 = 0;
    for (double x : v) s2 += (x - centre) * (x - centre);
    return std::sqrt(s2 / static_cast<double>(v.size()));
  };
  // Scatter about the truth (time: the line's own; losses: 0), against the mean sigma.
  const double time_scatter = rms_about(time, m.finish_s), line_scatter = rms_about(line, 0),
               ski_scatter = rms_about(ski, 0);
  EXPECT_GT(time_sigma, 0.5 * time_scatter);
  EXPECT_LT(time_sigma, 2.0 * time_scatter);
  EXPECT_GT(line_sigma, 0.5 * line_scatter);
  EXPECT_LT(line_sigma, 2.0 * line_scatter);
  EXPECT_GT(ski_sigma, 0.5 * ski_scatter);
  EXPECT_LT(ski_sigma, 2.0 * ski_scatter);
}

// The ideal run (best sectors) of sixteen copies of the perfect run, each with 0.5 m noise: the
// least of noisy sector times leans towards the noise (14.47 s against the optimal 15.59 s), but
// never beyond the ideal run's own uncertainty below the optimal line (its standard error 0.99 s,
// the sum of its sectors'; fails with none propagated); and it is no slower than the fastest of
// the runs it is made from.
TEST(RunSplit, IdealRunOfNoisyPerfectRunsIsNotFasterThanTheOptimumBeyondItsUncertainty) {
  const Solved& s = solved(kEightGates);
  const Motion m = integrate(s.course, s.result.line);
  model::SkiResult r = s.result;
  for (unsigned seed = 1; seed <= 16; ++seed) {
    r.runs.push_back(analyse_run(s.course, s.result, record(m, {0, 0, 1, 0.5, seed})));
    r.runs.back().name = "seed " + std::to_string(seed);
  }
  compare_runs(r);
  ASSERT_TRUE(r.ideal_run && r.ideal_run->time_sigma_s);
  const double optimal = *s.result.time_s, sigma = *r.ideal_run->time_sigma_s;
  EXPECT_GT(sigma, 0.01);
  EXPECT_GE(r.ideal_run->time_s, optimal - model::kNoiseSigmas * sigma);
  // The rule the report states: the chosen sectors' standard errors add linearly (recomputed
  // here from the runs; in quadrature the sum would be about 0.65 of this).
  double linear = 0;
  for (std::size_t k = 0; k < r.ideal_run->sectors.size(); ++k) {
    const auto best = std::find_if(r.runs.begin(), r.runs.end(), [&](const model::SkiRun& run) {
      return model::run_label(run) == r.ideal_run->sectors[k].run;
    });
    ASSERT_NE(best, r.runs.end());
    ASSERT_TRUE(best->sectors[k].t_sigma_s);
    linear += *best->sectors[k].t_sigma_s;
  }
  EXPECT_NEAR(sigma, linear, 1e-12);
  double fastest = INFINITY;
  for (const auto& run : r.runs) fastest = std::min(fastest, run.time_s);
  EXPECT_LE(r.ideal_run->time_s, fastest + 1e-9);
}

// Gates judged against the track's noise: a run clearing every pole by 1 m, recorded with
// 0.5 m noise, misses none (eight seeds).
TEST(RunSplit, NoisyRunClearOfEveryPoleMissesNone) {
  const Solved& s = solved(kSevenGates);
  const Motion clear = integrate(s.course, shifted_line(s.result, 1.0));
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const model::SkiRun run = analyse_run(s.course, s.result, record(clear, {0, 0, 1, 0.5, seed}));
    EXPECT_TRUE(run.missed_gates.empty()) << "seed " << seed;
    for (const auto& g : run.gates) EXPECT_GT(g.pole_distance_m, -1.0) << "seed " << seed;
  }
}

// The other side of the margin: gate 3 crossed 2 m on the wrong side is never passed and, with
// 0.5 m noise, missed for most seeds (-1.2 m measured, 1 standard error from the 0.5 m
// tolerance, is uncertain); crossed exactly at the tolerance (0.5 m inside), the track cannot
// tell, and says so: uncertain, not a coin toss between passed and missed. Noise-free, the first
// is missed and the second not (the tolerance is inclusive).
TEST(RunSplit, GateAtTheLimitIsUncertainAndAWrongSideGateMissed) {
  const Solved& s = solved(kSevenGates);
  const Motion wrong = integrate(s.course, shifted_line(s.result, 1.0, 3, -2.0));
  const Motion limit = integrate(s.course, shifted_line(s.result, 1.0, 3, -0.5));
  EXPECT_EQ(analyse_run(s.course, s.result, record(wrong, {})).gates[2].status, "missed");
  EXPECT_NE(analyse_run(s.course, s.result, record(limit, {})).gates[2].status, "missed");
  int missed = 0, uncertain = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const Recording r{0, 0, 1, 0.5, seed};
    const model::SkiRun bent = analyse_run(s.course, s.result, record(wrong, r));
    EXPECT_NE(bent.gates[2].status, "passed") << "seed " << seed;
    missed += bent.gates[2].status == "missed";
    const model::SkiRun at = analyse_run(s.course, s.result, record(limit, r));
    uncertain += at.gates[2].status == "uncertain";
    EXPECT_NE(at.gates[2].status, "missed") << "seed " << seed;
    for (int g : at.missed_gates) EXPECT_EQ(g, 3) << "seed " << seed;
  }
  EXPECT_GE(missed, 6);
  EXPECT_GE(uncertain, 6);
}

// Timing anchors: a run whose GNSS clock reads 0.4 s ahead of the timing system, with official
// times for the start, gate 3 and a finish 0.05 s after the line's own (the beam at the boots,
// the antenna on the body). The run is timed from the official times to the rounding of the
// clocks' 1e9 s; the track's own estimates sit beside them, each off by the clock's 0.4 s (the
// finish by 0.4 - 0.05 s), to within the start estimate's 0.03 s.
TEST(RunTiming, AnchoredRunIsTimedFromTheOfficialTimes) {
  const Solved& s = solved(kSevenGates);
  const Motion m = integrate(s.course, s.result.line);
  RunTrack run = record(m, {});
  constexpr double kTrueT0 = 1.7e9, kClock = 0.4, kBeam = 0.05, kStand = 2.037;
  run.t0_s = kTrueT0 + kClock;  // the fixes' times on the GNSS clock
  RunAnchors a;
  a.where = "timing.csv:2";
  a.start_s = kTrueT0 + kStand;
  a.finish_s = a.start_s + m.finish_s + kBeam;
  a.split_s.assign(s.course.gates.size(), std::nullopt);
  const double g3 = s.result.splits[2].t_s;
  a.split_s[2] = a.start_s + g3;
  const model::SkiRun r = analyse_run(s.course, s.result, run, &a);
  EXPECT_NEAR(r.time_s, a.finish_s - a.start_s, 1e-6);
  EXPECT_NEAR(r.gates[2].t_s, g3, 1e-6);
  EXPECT_EQ(r.timing, "timing.csv:2");
  ASSERT_EQ(r.anchors.size(), 3u);
  EXPECT_EQ(r.anchors[0].at, "start");
  EXPECT_EQ(r.anchors[1].at, "finish");
  EXPECT_EQ(r.anchors[2].at, "G3");
  EXPECT_NEAR(r.anchors[0].official_s, 0, 1e-6);
  EXPECT_NEAR(r.anchors[1].official_s, m.finish_s + kBeam, 1e-6);
  EXPECT_NEAR(r.anchors[0].difference_s, kClock, kTargetS);
  EXPECT_NEAR(r.anchors[1].difference_s, kClock - kBeam, kTargetS);
  EXPECT_NEAR(r.anchors[2].difference_s, kClock, kTargetS);
  for (const auto& x : r.anchors) EXPECT_NEAR(x.gnss_s - x.official_s, x.difference_s, 1e-9);
  // Without the anchors the same run is timed from its track: the line's own time.
  const model::SkiRun free = analyse_run(s.course, s.result, run);
  EXPECT_NEAR(free.time_s, m.finish_s, kTargetS);
  EXPECT_TRUE(free.anchors.empty());
}

// Timing tables: each bad row or header is refused at its file and line.
TEST(RunTiming, BadTablesNameTheFileAndLine) {
  using Rows = std::vector<std::vector<std::string>>;
  const Rows good = {{"run", "start_utc", "finish_utc", "split_2_utc"},
                     {"run 1", "2026-01-31T10:00:02.000Z", "2026-01-31T10:00:17.250Z", ""},
                     {"cleo", "3.5", "18.75", "9.25"}};
  const auto t = parse_timing(good, "t.csv", 3);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].run, "run 1");
  EXPECT_EQ(t[0].anchors.where, "t.csv:2");
  EXPECT_NEAR(t[0].anchors.finish_s - t[0].anchors.start_s, 15.25, 1e-6);
  EXPECT_FALSE(t[0].anchors.split_s[1]);
  EXPECT_DOUBLE_EQ(t[1].anchors.start_s, 3.5);
  EXPECT_DOUBLE_EQ(*t[1].anchors.split_s[1], 9.25);
  const std::vector<std::pair<Rows, std::string>> bad = {
      {{{"run", "start_utc"}, {"a", "1"}}, "t.csv:1: expected the header"},
      {{{"run", "start_utc", "finish_utc", "lap"}}, "t.csv:1: unknown column \"lap\""},
      {{{"run", "start_utc", "finish_utc", "split_4_utc"}}, "t.csv:1: column \"split_4_utc\""},
      {{good[0], good[1], {"b", "2026-01-31T10:00:61Z", "4", ""}}, "t.csv:3: column \"start_utc\""},
      {{good[0], {"b", "1", "2"}}, "t.csv:2: 3 fields, the header has 4"},
      {{good[0], {"b", "5", "4", ""}}, "t.csv:2: the finish time is not after"},
      {{good[0], good[1], good[1]}, "t.csv:3: run \"run 1\" given twice"},
  };
  for (const auto& [rows, message] : bad) {
    try {
      parse_timing(rows, "t.csv", 3);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace optiline::coach
