// The oracles (src/ski/README.md §Test oracles) on fine meshes (label slow: excluded from the ASan
// run).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "random_course.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

using test::options_for;

TEST(SlowOracles, CycloidWithinPointTwoPercentAt256Columns) {
  const Course c = load_course("embedded:cycloid");
  const double exact = test::cycloid_time(30, 20, 15);
  const DpSolution s = solve_dp_serial(build_mesh(c, 256, 16), options_for(c, true));
  ASSERT_TRUE(s.feasible);
  EXPECT_GT(s.time_s, exact);
  EXPECT_LT(s.time_s, exact * 1.002);
  EXPECT_NEAR(s.time_s, 6.1001, 2e-3);
}

TEST(SlowOracles, ChainOfCycloidsFine) {
  const Course c = load_course("embedded:chain-of-cycloids");
  double prev = 1e9;
  for (int cols : {64, 128}) {
    const DpSolution s = solve_dp_serial(build_mesh(c, cols, 12), options_for(c, true));
    ASSERT_TRUE(s.feasible);
    EXPECT_GT(s.time_s, 6.786456271);
    EXPECT_LT(s.time_s, prev);
    prev = s.time_s;
  }
  EXPECT_LT(prev, 6.786456271 * 1.003);
}

TEST(SlowOracles, FrictionBrachistochroneFine) {
  const Course c = load_course("embedded:friction-brachistochrone");
  const DpSolution s = solve_dp_serial(build_mesh(c, 192, 16), options_for(c, true));
  ASSERT_TRUE(s.feasible);
  EXPECT_GT(s.time_s, 6.8561801);
  EXPECT_LT(s.time_s, 6.8561801 * 1.001);
}

TEST(SlowOracles, RadiusModelIsMeshIndependent) {
  // The criterion: at the converged default (band refinement and polish), the radius
  // model's answer moves by less than 0.3% from rows_between 5 to 15, where eq. 29's moves
  // towards the no-elimination bound.
  Course c = load_course("embedded:gs-unsymmetric");
  c.turn = TurnModel::defaults(TurnModelKind::kRadius);
  SolveOptions o;
  o.backend = model::Backend::kSerial;
  o.progress = false;
  // The finer-mesh check (twice the rows, SLSQP's dense subproblem) would take a minute here;
  // what this test measures is the answers themselves.
  o.refine.check = false;
  std::vector<double> t;
  for (int rb : {5, 10, 15}) {
    o.rows_between = rb;
    const model::SkiResult r = solve_course(c, o);
    ASSERT_TRUE(r.time_s) << rb;
    ASSERT_TRUE(r.no_elimination.time_s) << rb;
    EXPECT_GT(*r.time_s, *r.no_elimination.time_s * 1.0005) << rb;  // the radius binds
    t.push_back(*r.time_s);
  }
  EXPECT_LT(std::fabs(t[2] - t[0]) / t[0], 0.003) << t[0] << " " << t[2];
  EXPECT_LT(std::fabs(t[1] - t[0]) / t[0], 0.003) << t[0] << " " << t[1];
}

TEST(MeshStudy, DefaultTimeDoesNotDependOnTheMesh) {
  // The suite's subset of tests/bench/ski_mesh_study_bench.cpp: an embedded example and a
  // seeded random course (tests/ski/random_course.hpp), rows_between 3 and 8 x columns 32 and
  // 64, every default time within 0.2% of the finest pairing's, above its no-elimination bound
  // and converged.
  std::vector<Course> courses = {load_course("embedded:gs-unsymmetric-realistic"),
                                 test::random_course(2203)};
  for (const Course& c : courses) {
    std::vector<double> t;
    for (int rb : {3, 8}) {
      for (int cols : {32, 64}) {
        SCOPED_TRACE(c.name + " rows_between " + std::to_string(rb) + " columns " +
                     std::to_string(cols));
        SolveOptions o = test::serial_options(cols, rb);
        const model::SkiResult r = solve_course(c, o);
        ASSERT_TRUE(r.time_s);
        ASSERT_TRUE(r.no_elimination.time_s);
        EXPECT_GT(*r.time_s, *r.no_elimination.time_s);
        EXPECT_TRUE(r.refinement.converged) << r.refinement.not_converged;
        // Robust search: no pass hands the next a slower line on the same rows (the rows
        // pass changes the rows, and keeps the faster of the carried and the splined line).
        const auto& passes = r.refinement.passes;
        for (std::size_t p = 1; p < passes.size(); ++p) {
          if (passes[p].kind == model::SkiPassKind::kRows) continue;
          ASSERT_TRUE(passes[p].time_s && passes[p - 1].time_s);
          EXPECT_LE(*passes[p].time_s, *passes[p - 1].time_s) << model::json_name(passes[p].kind);
        }
        t.push_back(*r.time_s);
      }
    }
    for (double v : t) EXPECT_NEAR(v, t.back(), 2e-3 * t.back()) << c.name;
  }
}

// The answer's polish runs every surrogate width to convergence: with 120 evaluations for the
// wide widths, random course 2200 at rows_between 8 stopped 0.68% above its rows_between 12
// answer (13.9125 s against 13.8187 s) and its finer-mesh check, started from that line, agreed.
TEST(MeshStudy, AnswerPolishDoesNotStopShortOnRandomCourse2200) {
  const Course c = test::random_course(2200);
  double t[2];
  const int rows[2] = {8, 12};
  for (int i = 0; i < 2; ++i) {
    SolveOptions o = test::serial_options(32, rows[i]);
    o.refine.check = false;  // the answers do not depend on it
    const model::SkiResult r = solve_course(c, o);
    ASSERT_TRUE(r.time_s);
    t[i] = *r.time_s;
  }
  EXPECT_NEAR(t[0], t[1], 2e-3 * t[1]);  // measured 13.8216 and 13.8187 s (0.021%)
}

// The finer-mesh check polishes fully on its finer mesh: started from the answer with only the
// narrowest surrogates, its polish stopped short and these two courses read "not converged"
// (0.226% and 0.348%) although a whole solve on the check's rows agrees with the answer.
TEST(MeshStudy, FinerMeshCheckAgreesOnRandomCourses) {
  for (unsigned seed : {2211u, 2212u}) {
    const Course c = test::random_course(seed);
    SCOPED_TRACE(c.name);
    const model::SkiResult r = solve_course(c, test::serial_options(c.columns, c.rows_between));
    ASSERT_TRUE(r.time_s && r.refinement.check && r.refinement.check->fine_time_s);
    EXPECT_TRUE(r.refinement.converged) << r.refinement.not_converged;
    const double rel = *r.refinement.check->error_estimate_s / *r.refinement.check->fine_time_s;
    EXPECT_LE(rel, 2e-3);
    EXPECT_GT(*r.refinement.check->fine_time_s, *r.time_s);  // finer rows see more of the skid
  }
}

// Random course 2237 at the default mesh (the one of 40 seeded courses, 2200-2239, that the
// first check left "not converged": 0.2004% on rows 0.85 m apart) converges by one escalation,
// its answer the check's, its check on rows 0.42 m apart 0.115% away. Break seen:
// max_escalations 0 (the first check's verdict).
TEST(MeshStudy, RandomCourse2237ConvergesAtTheDefaultMeshByEscalation) {
  const Course c = test::random_course(2237);
  const model::SkiResult r = solve_course(c, test::serial_options(c.columns, c.rows_between));
  const model::SkiRefinement& rf = r.refinement;
  ASSERT_TRUE(r.time_s);
  EXPECT_TRUE(rf.converged) << rf.not_converged;
  ASSERT_TRUE(rf.escalations);
  ASSERT_EQ(rf.escalations->size(), 1u);
  const model::SkiConvergenceCheck& e = rf.escalations->front();
  ASSERT_TRUE(e.fine_time_s && e.time_s);
  EXPECT_EQ(*e.fine_time_s, *r.time_s);
  EXPECT_GT(*e.fine_time_s, *e.time_s);  // the finer rows price the corners at the poles higher
  ASSERT_TRUE(rf.check && rf.check->fine_time_s);
  EXPECT_EQ(rf.check->rows_between, e.fine_rows_between);
  EXPECT_GT(*r.time_s, *r.no_elimination.time_s);
}

// On rows 0.25 m apart (the chain of cycloids at rows_between 39) the search itself falls short
// (8.2202 s against about 8.171 s on 1 m and 0.5 m rows) and each finer check shorter still
// (0.240% apart, then 1.47%): the finer meshes do not converge, so the escalation is undone and
// the answer is the one of the course's mesh, not converged. Break seen: no undo (the answer
// 8.3630 s, on rows_between 159).
TEST(MeshStudy, AnEscalationWhoseCheckDisagreesMoreIsUndone) {
  const Course c = load_course("embedded:chain-of-cycloids");
  SolveOptions o = test::serial_options(c.columns, 39);
  const model::SkiResult r = solve_course(c, o);
  o.refine.max_escalations = 0;
  const model::SkiResult first = solve_course(c, o);
  ASSERT_TRUE(r.time_s && first.time_s);
  EXPECT_FALSE(r.refinement.converged);
  EXPECT_FALSE(r.refinement.escalations);
  EXPECT_EQ(*r.time_s, *first.time_s);
  EXPECT_EQ(r.refinement.answer_rows_between, 39);
  ASSERT_TRUE(r.refinement.check);
  EXPECT_EQ(r.refinement.check->fine_rows_between, 79);
}

// Robust search on courses nobody tuned the engine for (tests/ski/random_course.hpp): on the
// same rows no pass (band, the band passes of the rows pass, the polish) is slower than the one
// before, and the answer is below its own search pass, with and without the finer-mesh check.
TEST(RobustSearch, NoPassIsSlowerOnTheSameRowsAndTheAnswerBeatsItsSearch) {
  for (unsigned seed = 2200; seed < 2208; ++seed) {
    const Course c = test::random_course(seed);
    SCOPED_TRACE(c.name);
    SolveOptions o = test::serial_options(c.columns, c.rows_between);
    o.refine.check = false;  // the passes do not depend on it
    const model::SkiResult r = solve_course(c, o);
    ASSERT_TRUE(r.time_s);
    std::optional<double> search;
    const auto& passes = r.refinement.passes;
    for (std::size_t p = 0; p < passes.size(); ++p) {
      ASSERT_TRUE(passes[p].time_s);
      const model::SkiPassKind kind = passes[p].kind;
      if (kind == model::SkiPassKind::kCoarse || kind == model::SkiPassKind::kBand)
        search = passes[p].time_s;
      if (p == 0 || kind == model::SkiPassKind::kRows) continue;  // other rows than before
      EXPECT_LE(*passes[p].time_s, *passes[p - 1].time_s) << model::json_name(kind);
    }
    ASSERT_TRUE(search);
    EXPECT_LT(*r.time_s, *search);
    EXPECT_EQ(passes.back().kind, model::SkiPassKind::kPolish);
    EXPECT_EQ(*passes.back().time_s, *r.time_s);
  }
}

// Every hand-over between row sets (src/ski/README.md §Robust search) starts the next step from
// a line no slower than the one before, re-sampled onto the new rows (the same polyline, x linear
// in y between its rows) and timed there with the same model: the rows pass (after its band
// passes) against the search's line, and the finer-mesh check against the answer's line. The
// check's re-sampled time is recomputed here from the answer's own line.
TEST(RobustSearch, NoHandOverIsSlowerThanThePreviousLineResampled) {
  std::vector<Course> courses;
  for (const std::string& name : embedded_course_names())
    courses.push_back(load_course("embedded:" + name));
  for (unsigned seed = 2200; seed < 2208; ++seed) courses.push_back(test::random_course(seed));
  for (const Course& c : courses) {
    SCOPED_TRACE(c.name);
    const model::SkiResult r = solve_course(c, test::serial_options(c.columns, c.rows_between));
    ASSERT_TRUE(r.time_s);
    int rows_passes = 0;
    for (const model::SkiPass& pass : r.refinement.passes) {
      if (pass.kind != model::SkiPassKind::kRows) continue;
      ++rows_passes;
      ASSERT_TRUE(pass.time_s && pass.carried_time_s);
      EXPECT_LE(*pass.time_s, *pass.carried_time_s);
    }
    EXPECT_LE(rows_passes, 1);  // none where the course's rows are already 2 m apart
    if (c.name.find("giant slalom") != std::string::npos || c.name.rfind("random", 0) == 0) {
      EXPECT_EQ(rows_passes, 1);
    }
    ASSERT_TRUE(r.refinement.check && r.refinement.check->fine_time_s &&
                r.refinement.check->carried_time_s);
    const model::SkiConvergenceCheck& ck = *r.refinement.check;
    // The answer's polyline on the check's rows, by the tests' own interpolation.
    const Mesh fine = build_mesh(c, ck.fine_columns, ck.fine_rows_between);
    std::vector<double> lx, ly;
    for (const model::SkiNode& n : r.line) {
      lx.push_back(n.x);
      ly.push_back(n.y);
    }
    const DpSolution carried =
        simulate_path(test::resample(lx, ly, fine), test::row_ys_of(fine), course_dp_options(c));
    ASSERT_TRUE(carried.feasible);
    EXPECT_NEAR(carried.time_s, *ck.carried_time_s, 1e-9 * carried.time_s);
    EXPECT_LE(*ck.fine_time_s, carried.time_s * (1 + 1e-12));
  }
}

}  // namespace
}  // namespace optiline::ski
