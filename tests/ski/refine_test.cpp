// Successive band refinement and the continuous polish (src/ski/README.md §Refinement and polish):
// no step raises the time, the reported time is the true model's re-simulation of the reported
// line, nested convergence tables are monotone, the oracles are reached closer and at lower cost
// than by a single fine mesh, switching refinement off is the paper's single mesh, bad options are
// errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "random_course.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski/refine.hpp"
#include "ski/solve_option.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

/** The true model's time of the result's line, re-simulated from its node coordinates. */
DpSolution resimulate(const model::SkiResult& r, const Course& c, bool no_elimination,
                      const std::vector<model::SkiNode>& line) {
  std::vector<double> x, y;
  for (const auto& n : line) {
    x.push_back(n.x);
    y.push_back(n.y);
  }
  DpOptions d = test::options_for(c, no_elimination);
  d.model = r.parameters.model;
  return simulate_path(x, y, d);
}

void expect_passes_never_raise_time(const model::SkiResult& r, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_GE(r.refinement.passes.size(), 2u);
  EXPECT_EQ(r.refinement.passes.front().kind, model::SkiPassKind::kCoarse);
  for (std::size_t p = 1; p < r.refinement.passes.size(); ++p) {
    const auto& a = r.refinement.passes[p - 1];
    const auto& b = r.refinement.passes[p];
    ASSERT_TRUE(a.time_s && b.time_s) << p;
    EXPECT_LE(*b.time_s, *a.time_s) << model::json_name(b.kind) << " pass " << p;
    ASSERT_TRUE(a.no_elimination_time_s && b.no_elimination_time_s) << p;
    EXPECT_LE(*b.no_elimination_time_s, *a.no_elimination_time_s)
        << model::json_name(b.kind) << " pass " << p;
  }
  ASSERT_TRUE(r.time_s);
  EXPECT_EQ(*r.time_s, *r.refinement.passes.back().time_s);
  // The feasible line never beats the no-elimination line of the same search.
  EXPECT_GE(*r.time_s, *r.no_elimination.time_s * (1 - 1e-12));
}

TEST(Refine, NoPassAndNoPolishRaisesTheTimeOnAnyExample) {
  for (const auto& name : embedded_course_names()) {
    const Course c = test::penalty_course("embedded:" + name);
    const model::SkiResult r = solve_course(c, test::serial_options(12, 3));
    expect_passes_never_raise_time(r, name);
    EXPECT_EQ(r.refinement.passes.back().kind, model::SkiPassKind::kPolish) << name;
    // The reported time is the true model's re-simulation of the reported line (polish
    // included), for both lines.
    const DpSolution main = resimulate(r, c, false, r.line);
    ASSERT_TRUE(main.feasible) << name;
    EXPECT_NEAR(main.time_s, *r.time_s, 1e-12 * main.time_s) << name;
    const DpSolution ne = resimulate(r, c, true, r.no_elimination.line);
    ASSERT_TRUE(ne.feasible) << name;
    EXPECT_NEAR(ne.time_s, *r.no_elimination.time_s, 1e-12 * ne.time_s) << name;
  }
}

TEST(Refine, WorksForTheNumericModelWithFrictionAndDrag) {
  // Two gates with the paper's friction and drag (the numeric model costs about a microsecond a
  // segment, so the course is short).
  const Course c = test::course_from(
      R"("slope_deg": 15, "corridor": {"x_min": -10, "x_max": 10}, "start": {"x": 0, "y": 0},
      "gates": [{"x": 2.5, "y": 12, "pass": "right", "width": 6},
                {"x": -2.5, "y": 24, "pass": "left", "width": 6}],
      "finish": {"x_min": -4, "x_max": 4, "y": 36}, "skier": {"mu": 0.12, "k": 0.05})");
  SolveOptions o = test::serial_options(6, 2);
  o.model = SegmentModelKind::kNumeric;
  o.refine.max_passes = 2;
  o.refine.band_nodes = 7;
  const model::SkiResult r = solve_course(c, o);
  expect_passes_never_raise_time(r, "numeric");
  EXPECT_LT(*r.time_s, *r.refinement.passes.front().time_s);  // refinement helped
  const DpSolution re = resimulate(r, c, false, r.line);
  EXPECT_NEAR(re.time_s, *r.time_s, 1e-12 * re.time_s);
}

TEST(Refine, SwitchedOffItIsThePapersSingleMesh) {
  const Course c = load_course("embedded:gs-unsymmetric");
  SolveOptions o = test::serial_options(16, 2);
  o.refine.enabled = false;
  o.refine.polish = false;
  const model::SkiResult r = solve_course(c, o);
  const DpSolution dp = solve_dp_serial(build_mesh(c, 16, 2), test::options_for(c, false));
  ASSERT_TRUE(r.time_s && dp.feasible);
  EXPECT_EQ(*r.time_s, dp.time_s);
  ASSERT_EQ(r.refinement.passes.size(), 1u);
  EXPECT_FALSE(r.refinement.enabled);
  EXPECT_FALSE(r.refinement.converged);  // nothing was refined, so nothing is claimed
  EXPECT_FALSE(r.refinement.error_estimate_s);
  for (std::size_t i = 0; i < r.line.size(); ++i) EXPECT_EQ(r.line[i].column, dp.nodes[i]) << i;
}

TEST(Refine, ConvergenceFlagFollowsTheToleranceAndTheFinerMeshCheck) {
  const Course c = load_course("embedded:gs-symmetric");  // the carve model
  SolveOptions o = test::serial_options(16, 3);
  o.refine.max_passes = 1;
  o.refine.tolerance = 1e-12;
  const model::SkiResult one = solve_course(c, o);
  EXPECT_FALSE(one.refinement.converged);  // one pass cannot meet 1e-12
  EXPECT_NE(one.refinement.not_converged.find("band passes"), std::string::npos)
      << one.refinement.not_converged;
  o.refine.max_passes = 30;
  o.refine.tolerance = 1e-3;
  const model::SkiResult r = solve_course(c, o);
  ASSERT_TRUE(r.refinement.converged) << r.refinement.not_converged;
  EXPECT_EQ(r.refinement.not_converged, "");
  // The finer-mesh check is recorded: nested finer rows and columns, and it agreed.
  ASSERT_TRUE(r.refinement.check);
  const model::SkiConvergenceCheck& ck = *r.refinement.check;
  EXPECT_EQ(ck.rows_between, r.refinement.answer_rows_between);
  EXPECT_EQ(ck.fine_rows_between, 2 * ck.rows_between + 1);
  EXPECT_EQ(ck.fine_columns, 31);
  ASSERT_TRUE(ck.fine_time_s && ck.error_estimate_s && ck.time_s);
  EXPECT_EQ(*ck.time_s, *r.time_s);
  EXPECT_NEAR(*ck.error_estimate_s, std::fabs(*ck.fine_time_s - *r.time_s), 1e-12);
  EXPECT_LE(*ck.error_estimate_s, ck.tolerance * *ck.fine_time_s);
  // The last band pass changed the time by no more than the tolerance; the one before by more.
  std::vector<double> band;
  for (const auto& p : r.refinement.passes)
    if (p.kind == model::SkiPassKind::kBand || p.kind == model::SkiPassKind::kCoarse)
      band.push_back(*p.time_s);
  ASSERT_GE(band.size(), 3u);
  const double last = (band[band.size() - 2] - band.back()) / band.back();
  const double before = (band[band.size() - 3] - band[band.size() - 2]) / band[band.size() - 2];
  EXPECT_LE(last, 1e-3);
  EXPECT_GT(before, 1e-3);
  // Eq. 29 has no continuous limit: its finer-mesh check disagrees, and the answer says so.
  const model::SkiResult pen = solve_course(test::penalty_course("embedded:gs-symmetric"), o);
  EXPECT_FALSE(pen.refinement.converged);
  EXPECT_NE(pen.refinement.not_converged.find("finer mesh"), std::string::npos)
      << pen.refinement.not_converged;
  EXPECT_FALSE(pen.refinement.escalations);  // no continuous limit to escalate towards
  // A check with an impossible tolerance is never met.
  o.refine.check_tolerance = 1e-12;
  EXPECT_FALSE(solve_course(c, o).refinement.converged);
}

// Each rule behind `converged` on its own (a synthetic refinement record, so that a rule the real
// examples never trip, a line that stops or an answer 1% above its search, is still exercised).
TEST(Refine, NotConvergedNamesTheFirstRuleThatFails) {
  RefineOptions ro;  // tolerance 1e-4, check tolerance 0.2%
  model::SkiRefinement rf;
  rf.enabled = true;
  model::SkiConvergenceCheck ck;
  ck.fine_rows_between = 23;
  ck.fine_columns = 127;
  ck.time_s = 10.0;
  ck.fine_time_s = 10.019;  // 0.19% apart: agrees
  ck.error_estimate_s = 0.019;
  rf.check = ck;
  DpSolution line;
  line.feasible = true;
  line.time_s = 10.0;
  line.v_out_mps = {0, 5, 6, 7, 8};
  auto reason = [&](std::optional<double> search, bool band = true) {
    return not_converged_reason(rf, line, search, band, ro);
  };
  auto names = [](const std::string& why, const char* what) {
    return why.find(what) != std::string::npos;
  };
  EXPECT_EQ(reason(10.05), "");
  // At most 1% above its own search pass; 1.01% is too much.
  EXPECT_EQ(reason(10.0 / 1.0099), "");
  EXPECT_TRUE(names(reason(10.0 / 1.0101), "above its own search pass")) << reason(9.9);
  EXPECT_TRUE(names(reason(10.05, false), "band passes did not meet the tolerance"));
  // The finer-mesh check: 0.21% apart is a disagreement, no check or no feasible check line too.
  rf.check->fine_time_s = 10.021;
  rf.check->error_estimate_s = 0.021;
  EXPECT_TRUE(names(reason(10.05), "differs by 0.21%")) << reason(10.05);
  rf.check->fine_time_s.reset();
  EXPECT_TRUE(names(reason(10.05), "finer-mesh check found no feasible line"));
  rf.check.reset();
  EXPECT_TRUE(names(reason(10.05), "no finer-mesh check ran"));
  rf.check = ck;
  // A line that stops at an interior node is never converged, whatever else holds.
  line.v_out_mps[2] = 0;
  EXPECT_TRUE(names(reason(10.05), "stops at a node"));
  line.v_out_mps[2] = 6;
  line.feasible = false;
  EXPECT_EQ(reason(10.05), "no feasible line");
  rf.enabled = false;
  EXPECT_TRUE(names(reason(10.05), "no refinement ran"));
}

// After escalations the reason says how far they went and which check still disagrees.
TEST(Refine, NotConvergedAfterEscalationsNamesTheMeshesHandedOn) {
  RefineOptions ro;
  model::SkiRefinement rf;
  rf.enabled = true;
  model::SkiConvergenceCheck e1, e2, ck;
  e1.rows_between = 4;
  e1.fine_rows_between = 9;
  e2.rows_between = 9;
  e2.fine_rows_between = 19;
  ck.rows_between = 19;
  ck.fine_rows_between = 39;
  ck.fine_columns = 505;
  ck.time_s = 10.0;
  ck.fine_time_s = 10.03;
  ck.error_estimate_s = 0.03;
  rf.check = ck;
  rf.escalations = std::vector<model::SkiConvergenceCheck>{e1, e2};
  DpSolution line;
  line.feasible = true;
  line.time_s = 10.0;
  line.v_out_mps = {0, 5, 6, 7, 8};
  EXPECT_EQ(not_converged_reason(rf, line, 10.05, true, ro),
            "after 2 escalations (rows_between 4 -> 9 -> 19), a finer mesh (rows_between 39, 505 "
            "columns) differs by 0.299%, more than the tolerance 0.2%");
  rf.escalations->pop_back();
  EXPECT_EQ(not_converged_reason(rf, line, 10.05, true, ro).rfind("after 1 escalation (", 0), 0u);
  // An escalation undone (its check disagreed by more still) is named after the check it left.
  model::SkiConvergenceCheck undone;
  undone.fine_rows_between = 79;
  undone.fine_time_s = 10.15;
  undone.error_estimate_s = 0.15;
  EXPECT_NE(not_converged_reason(rf, line, 10.05, true, ro, &undone)
                .find("; its answer, checked on rows_between 79, differed by 1.48%, more again"),
            std::string::npos)
      << not_converged_reason(rf, line, 10.05, true, ro, &undone);
  // The last check agreeing is converged, however many escalations came before.
  rf.check->fine_time_s = 10.01;
  rf.check->error_estimate_s = 0.01;
  EXPECT_EQ(not_converged_reason(rf, line, 10.05, true, ro), "");
}

// The chain of cycloids at its own mesh (64 columns, rows_between 4: its answer's rows 2 m apart)
// turns through each through-gate with a corner between carved arcs at the ski's 15 m (the line
// must pass the point), and its check on rows 1 m apart disagrees by 0.25%: that finer mesh's
// answer is the answer (a whole solve there gives the same time) and agrees with its own check
// on rows 0.5 m apart (src/ski/README.md §Honest convergence). Break seen: max_escalations 0
// (the first check's verdict, "differs by 0.253%").
TEST(Refine, ChainOfCycloidsConvergesAtItsOwnMeshByEscalation) {
  const Course c = load_course("embedded:chain-of-cycloids");
  const SolveOptions o = test::serial_options(c.columns, c.rows_between);
  const model::SkiResult r = solve_course(c, o);
  const model::SkiRefinement& rf = r.refinement;
  ASSERT_TRUE(r.time_s);
  EXPECT_TRUE(rf.converged) << rf.not_converged;
  ASSERT_TRUE(rf.escalations);
  ASSERT_EQ(rf.escalations->size(), 1u);
  const model::SkiConvergenceCheck& e = rf.escalations->front();
  EXPECT_EQ(e.rows_between, 4);
  EXPECT_EQ(e.columns, 64);
  EXPECT_EQ(e.fine_rows_between, 9);
  EXPECT_EQ(e.fine_columns, 127);
  ASSERT_TRUE(e.time_s && e.fine_time_s && e.error_estimate_s);
  EXPECT_GT(*e.error_estimate_s, e.tolerance * *e.fine_time_s);  // it disagreed
  EXPECT_EQ(*e.fine_time_s, *r.time_s);                          // and its answer is the answer
  // The answer lies on the finer mesh, and its check is one step finer again.
  EXPECT_EQ(rf.answer_rows_between, 9);
  EXPECT_EQ(r.mesh.rows_between, 9);
  EXPECT_EQ(r.mesh.columns, 127);
  ASSERT_TRUE(rf.check && rf.check->fine_time_s && rf.check->error_estimate_s);
  EXPECT_EQ(rf.check->rows_between, 9);
  EXPECT_EQ(rf.check->fine_rows_between, 19);
  EXPECT_EQ(*rf.check->time_s, *r.time_s);
  EXPECT_LE(*rf.check->error_estimate_s, rf.check->tolerance * *rf.check->fine_time_s);
  // The line is that mesh's: re-simulated from its nodes it has the answer's time, and a whole
  // solve on that mesh (no escalation) gives the same time (measured 8.16548 s both).
  EXPECT_NEAR(resimulate(r, c, false, r.line).time_s, *r.time_s, 1e-9);
  SolveOptions fine = test::serial_options(127, 9);
  fine.refine.max_escalations = 0;
  const model::SkiResult direct = solve_course(c, fine);
  ASSERT_TRUE(direct.time_s);
  EXPECT_NEAR(*direct.time_s, *r.time_s, 1e-4 * *r.time_s);
  ASSERT_TRUE(r.no_elimination.time_s);
  EXPECT_GT(*r.time_s, *r.no_elimination.time_s);
}

// Escalation is bounded: with a tolerance no check meets it stops after max_escalations, each
// step recorded, not converged with the reason of the last check.
TEST(Refine, EscalationIsBoundedAndRecorded) {
  const Course c = load_course("embedded:chain-of-cycloids");
  SolveOptions o = test::serial_options(c.columns, c.rows_between);
  o.refine.check_tolerance = 1e-9;
  o.refine.max_escalations = 1;
  const model::SkiResult r = solve_course(c, o);
  EXPECT_FALSE(r.refinement.converged);
  ASSERT_TRUE(r.refinement.escalations);
  ASSERT_EQ(r.refinement.escalations->size(), 1u);
  EXPECT_EQ(r.refinement.not_converged.rfind("after 1 escalation (rows_between 4 -> 9), a finer "
                                             "mesh (rows_between 19, 253 columns) differs by",
                                             0),
            0u)
      << r.refinement.not_converged;
  o.refine.max_escalations = 0;
  const model::SkiResult none = solve_course(c, o);
  EXPECT_FALSE(none.refinement.escalations);
  EXPECT_EQ(none.refinement.check->rows_between, 4);
}

// Column counts that are not nested (7, 11, 15 ... intervals) made the first version's table
// non-monotone; each mesh now contains the previous one's nodes.
TEST(Refine, NestedConvergenceTablesAreMonotone) {
  for (const char* name : {"gs-symmetric", "gs-unsymmetric-friction", "cycloid"}) {
    const Course c = load_course(std::string("embedded:") + name);
    SolveOptions o = test::serial_options(8, 3);
    o.refine.enabled = false;
    o.refine.polish = false;
    o.convergence = {8, 12, 16, 20, 24, 28, 32};
    const model::SkiResult r = solve_course(c, o);
    ASSERT_EQ(r.convergence.size(), o.convergence.size());
    for (std::size_t i = 1; i < r.convergence.size(); ++i) {
      ASSERT_TRUE(r.convergence[i].time_s && r.convergence[i - 1].time_s) << name;
      EXPECT_LE(*r.convergence[i].time_s, *r.convergence[i - 1].time_s) << name << " " << i;
      EXPECT_LE(*r.convergence[i].no_elimination_time_s,
                *r.convergence[i - 1].no_elimination_time_s)
          << name << " " << i;
    }
  }
}

/** The no-elimination time of a refined solve from a coarse mesh and of one single fine mesh. */
struct OracleRun {
  double refined_s = 0, single_s = 0;
  std::int64_t refined_sims = 0, single_sims = 0;
};

OracleRun oracle_run(const std::string& name, int coarse, int fine, int rows_between) {
  const Course c = load_course("embedded:" + name);
  SolveOptions o = test::serial_options(coarse, rows_between);
  o.no_elimination = true;
  const model::SkiResult r = solve_course(c, o);
  const DpSolution s =
      solve_dp_serial(build_mesh(c, fine, rows_between), test::options_for(c, true));
  return {*r.time_s, s.time_s, r.simulations, s.simulations};
}

// The oracles (src/ski/README.md §Test oracles) on the rows of the slow single-mesh tests
// (slow_test.cpp: 0.2% at 256 columns, 0.3% at 128, 0.1% at 192): from 16 coarse columns the
// refined, polished line is within half those tolerances, closer than a single 128-column mesh on
// the same rows, with fewer simulations than that mesh, and never beats the oracle.
TEST(Refine, OraclesCloserAndCheaperThanASingleFineMesh) {
  struct Case {
    const char* name;
    double oracle_s;
    int rows_between;
    double tol;  // relative distance above the oracle
  };
  for (const Case& k : {Case{"cycloid", test::cycloid_time(30, 20, 15), 16, 1e-3},
                        Case{"chain-of-cycloids", 6.786456271, 12, 1.5e-3},
                        Case{"friction-brachistochrone", 6.8561801, 16, 5e-4}}) {
    SCOPED_TRACE(k.name);
    const OracleRun run = oracle_run(k.name, 16, 128, k.rows_between);
    EXPECT_GE(run.refined_s, k.oracle_s * (1 - 1e-9));
    EXPECT_LE(run.refined_s, k.oracle_s * (1 + k.tol));
    EXPECT_LT(run.refined_s, run.single_s);
    EXPECT_LT(run.refined_sims, run.single_sims);
    std::printf("%s: refined %.7f s (%lld sims), single 128 columns %.7f s (%lld sims)\n", k.name,
                run.refined_s, static_cast<long long>(run.refined_sims), run.single_s,
                static_cast<long long>(run.single_sims));
  }
}

TEST(Refine, BadOptionsAreInputErrors) {
  const Course c = load_course("embedded:cycloid");
  auto option_of = [&](const SolveOptions& o) {
    try {
      (void)solve_course(c, o);
    } catch (const OptionError& e) {
      return e.option();
    }
    return SolveOption::kModel;
  };
  for (double tol : {0.0, -1e-3, 1.0, std::nan("")}) {
    SolveOptions o = test::serial_options(8, 1);
    o.refine.tolerance = tol;
    EXPECT_EQ(option_of(o), SolveOption::kRefineTolerance) << tol;
  }
  for (int passes : {-1, 51}) {
    SolveOptions o = test::serial_options(8, 1);
    o.refine.max_passes = passes;
    EXPECT_EQ(option_of(o), SolveOption::kRefinePasses) << passes;
  }
}

}  // namespace
}  // namespace optiline::ski

namespace optiline::ski {
namespace {

// Robust search (src/ski/README.md §Robust search): a line handed from one set of rows to another
// is never slower than the same polyline re-sampled onto the new rows (x linear in y between the
// old rows, interpolated here by the test's own code) and timed there. Random zig-zag lines on
// random courses: their natural spline overshoots and is clamped to the rows' intervals, so here
// the re-sampled polyline is the faster candidate (on the solver's DP lines the spline usually
// is). Break seen: the spline handed on whatever its time (all 100 zig-zag lines slower than
// their re-sampled selves, e.g. 28.95 s against 27.20 s).
TEST(RobustSearch, AHandOverIsNeverSlowerThanTheLineResampled) {
  int lines = 0;
  for (unsigned seed = 2200; seed < 2210; ++seed) {
    const Course c = test::random_course(seed);
    SCOPED_TRACE(c.name);
    const Mesh from = build_mesh(c, 32, 3), to = build_mesh(c, 32, 7);
    const DpOptions d = course_dp_options(c);
    std::vector<double> y;
    for (const MeshRow& row : from.rows) y.push_back(row.y_m);
    std::mt19937 rng(seed);
    for (int k = 0; k < 10; ++k) {
      // A random line moving at most 3 m across from row to row, inside every row's interval.
      std::vector<double> x;
      double prev = c.start_x_m;
      for (const MeshRow& row : from.rows) {
        const double lo = std::max(row.x_min_m, std::min(prev - 3, row.x_max_m));
        const double hi = std::min(row.x_max_m, std::max(prev + 3, row.x_min_m));
        prev = std::uniform_real_distribution<double>(lo, hi)(rng);
        x.push_back(prev);
      }
      const DpSolution line = simulate_path(x, y, d);
      if (!line.feasible) continue;
      ++lines;
      const DpSolution resampled = simulate_path(test::resample(x, y, to), test::row_ys_of(to), d);
      const LineOnRows handed = line_onto_rows(from, x, line, to, d);
      ASSERT_TRUE(resampled.feasible && handed.line.feasible && handed.carried_time_s);
      EXPECT_NEAR(*handed.carried_time_s, resampled.time_s, 1e-9 * resampled.time_s);
      EXPECT_LE(handed.line.time_s, resampled.time_s * (1 + 1e-12));  // the two interpolations'
                                                                      // rounding
      // The handed line is what its x gives on the new rows.
      EXPECT_EQ(simulate_path(handed.x_m, test::row_ys_of(to), d).time_s, handed.line.time_s);
    }
  }
  EXPECT_GE(lines, 50);
}

}  // namespace
}  // namespace optiline::ski
