// DP and exact mode against brute-force enumeration of every line on tiny meshes
// (src/ski/README.md §Test oracles), and how often / by how much the min-T-per-edge heuristic
// loses.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>

#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski_test_support.hpp"
#include "test_seed.hpp"

namespace optiline::ski {
namespace {

using test::brute_force;
using test::options_for;

/** Fixed seed, overridable with OPTILINE_SEED (tests/test_seed.hpp). */
unsigned seed() { return static_cast<unsigned>(optiline::test::test_seed()); }

/** A random tiny course: 1-2 gates (left, right or through), C <= 4, R <= 7. */
struct Tiny {
  Course course;
  int columns = 3, rows_between = 0;
};

Tiny random_tiny(std::mt19937& rng) {
  Tiny t;
  // Steps of 5-10 m; half the gates "through", a quarter each "right" and "left".
  t.course = test::random_tiny_course(
      rng, {.step_min_m = 5, .step_span_m = 5, .through = 0.5, .mu_max_pct = 15, .k_max_pct = 6});
  std::uniform_real_distribution<double> u(0, 1);
  t.columns = 3 + (u(rng) < 0.5);
  t.rows_between = t.course.gates.size() == 1 ? 1 + (u(rng) < 0.5) : (u(rng) < 0.5);
  return t;
}

TEST(BruteForce, RandomTinyMeshesBothModes) {
  std::mt19937 rng(seed());
  // Per mode (0: turn penalty, 1: no elimination): feasible cases, heuristic losses, worst loss.
  int cases = 0, suboptimal[2] = {0, 0}, feasible[2] = {0, 0};
  double worst[2] = {0, 0};
  for (int n = 0; n < 450; ++n) {
    const Tiny t = random_tiny(rng);
    const Mesh m = build_mesh(t.course, t.columns, t.rows_between);
    ASSERT_LE(m.row_count(), 7);
    for (bool ne : {false, true}) {
      const DpOptions h = options_for(t.course, ne, false), x = options_for(t.course, ne, true);
      const DpSolution bf = brute_force(m, h);
      const DpSolution hs = solve_dp_serial(m, h), xs = solve_dp_serial(m, x);
      ++cases;
      ASSERT_EQ(bf.feasible, xs.feasible) << "case " << n;
      if (!bf.feasible) {
        EXPECT_FALSE(hs.feasible);
        continue;
      }
      ++feasible[ne];
      // Exact mode is the optimum of the mesh; the heuristic never beats it.
      EXPECT_NEAR(xs.time_s, bf.time_s, 1e-12 * bf.time_s) << "case " << n;
      ASSERT_TRUE(hs.feasible) << "case " << n;
      EXPECT_GE(hs.time_s, bf.time_s * (1 - 1e-12)) << "case " << n;
      EXPECT_LE(xs.time_s, hs.time_s * (1 + 1e-12)) << "case " << n;
      const bool path_independent =
          ne && t.course.skier.mu == 0 && t.course.skier.k_per_m == 0 && t.course.skier.carry == 1;
      if (path_independent) {
        // Speed depends only on height: min-T per edge is exact.
        EXPECT_NEAR(hs.time_s, bf.time_s, 1e-12 * bf.time_s) << "case " << n;
      }
      const double loss = hs.time_s / bf.time_s - 1;
      if (loss > 1e-12) {
        ++suboptimal[ne];
        worst[ne] = std::max(worst[ne], loss);
      }
    }
  }
  std::printf(
      "%d solves; heuristic sub-optimal with the turn penalty in %d of %d feasible "
      "(worst %.3f%%), without elimination in %d of %d (worst %.3f%%)\n",
      cases, suboptimal[0], feasible[0], 100 * worst[0], suboptimal[1], feasible[1],
      100 * worst[1]);
  RecordProperty("heuristic_suboptimal", suboptimal[0] + suboptimal[1]);
  RecordProperty("feasible_cases", feasible[0] + feasible[1]);
  EXPECT_GT(feasible[0] + feasible[1], 400);
  // The heuristic is a heuristic (src/ski/README.md §Dynamic programming).
  EXPECT_GT(suboptimal[0] + suboptimal[1], 0);
}

TEST(BruteForce, DefaultModeProvablySubOptimalExactModeOptimal) {
  // Found by a random search like the one above and fixed here; brute force is the proof.
  const Course c = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": -6, "x_max": 6},
      "start": {"x": 0, "y": 0},
      "gates": [{"x": -5, "y": 4, "pass": "left"}, {"x": 2, "y": 11, "pass": "through"}],
      "finish": {"x_min": -6, "x_max": 6, "y": 20},
      "skier": {"mu": 0.04, "k": 0})");
  const Mesh m = build_mesh(c, 3, 1);
  const DpOptions h = options_for(c, false, false), x = options_for(c, false, true);
  const DpSolution bf = brute_force(m, h), hs = solve_dp_serial(m, h), xs = solve_dp_serial(m, x);
  ASSERT_TRUE(bf.feasible && hs.feasible && xs.feasible);
  EXPECT_NEAR(xs.time_s, bf.time_s, 1e-12 * bf.time_s);
  EXPECT_EQ(xs.nodes, bf.nodes);
  EXPECT_GT(hs.time_s, bf.time_s * 1.005);  // loses 0.6%
  EXPECT_NE(hs.nodes, bf.nodes);
  EXPECT_GT(xs.labels, 0);
}

}  // namespace
}  // namespace optiline::ski
