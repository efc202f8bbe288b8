// The continuous polish (polish.hpp): its gradients (central and forward differences) against
// brute-force central differences of the whole line's time, and the second stage that moves the
// y of rows between key rows.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski/polish.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

/** Central difference of the whole line's time in one coordinate, every segment re-simulated. */
double brute_derivative(std::vector<double> x, std::vector<double> y, const DpOptions& d,
                        const TurnFactorFn* factor, std::size_t r, bool in_y) {
  const double h = 1e-5;
  double& c = (in_y ? y : x)[r];
  const double keep = c;
  c = keep + h;
  const double tp = simulate_path(x, y, d, factor).time_s;
  c = keep - h;
  const double tm = simulate_path(x, y, d, factor).time_s;
  return (tp - tm) / (2 * h);
}

TEST(Polish, GradientEqualsBruteForceDifferencesOfTheWholeLine) {
  // Wavy lines down 60 m; skiers without and with friction and drag; the smooth no-elimination
  // turn, a smooth surrogate factor (cos^2 at every node) and the radius model's carved
  // surrogate with a lateral-acceleration cap.
  // Deterministic irregularity (no seed needed): a second, incommensurate wave.
  auto jitter = [](int r, int trial) { return 1.5 * std::sin(7.3 * r + 1.7 * trial); };
  const Course c = load_course("embedded:gs-unsymmetric-realistic");
  const TurnFactorFn cos2 = [](int, double cd) { return cd * cd; };
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> x, y;
    for (int r = 0; r <= 24; ++r) {
      y.push_back(2.5 * r + (r > 0 && r < 24 ? 0.4 * jitter(r, trial) : 0));
      x.push_back(r == 0 ? 0 : 3 * std::sin(0.45 * r) + 0.3 * jitter(r + 50, trial));
    }
    DpOptions d = test::options_for(c, true);
    if (trial % 2) d.skier.mu = 0, d.skier.k_per_m = 0;
    const TurnFactorFn* factor = nullptr;
    if (trial == 2 || trial == 3) {
      factor = &cos2;
      d.no_elimination = false;
    }
    if (trial >= 4) {
      d.no_elimination = false;
      d.turn = TurnModel::defaults(TurnModelKind::kRadius);
      d.turn.min_radius_m = 0;  // every node carved (the polish's surrogate)
      d.turn.max_lateral_g = 2.5;
    }
    std::vector<double> gx, gy;
    const double t = path_time_gradient(x, y, d, factor, gx, gy);
    ASSERT_TRUE(std::isfinite(t)) << trial;
    EXPECT_NEAR(t, simulate_path(x, y, d, factor).time_s, 1e-12 * t);
    for (std::size_t r = 1; r < x.size(); ++r) {
      for (bool in_y : {false, true}) {
        const double g = (in_y ? gy : gx)[r];
        const double b = brute_derivative(x, y, d, factor, r, in_y);
        EXPECT_NEAR(g, b, 2e-5 * (1 + std::fabs(b)))
            << "trial " << trial << " row " << r << (in_y ? " y" : " x");
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 24 * 2);
}

TEST(Polish, ForwardGradientOfTheLbfgsObjectivesEqualsBruteForceDifferences) {
  // What the L-BFGS polishes differentiate: the carve model's surrogate at its narrowest and a
  // wide width (so that turns sit on both sides of the rounded kinks) and the no-elimination
  // line, with friction and drag and without, by forward differences from the line's own
  // states; against central differences of the whole line, every segment re-simulated.
  auto jitter = [](int r, int trial) { return 1.5 * std::sin(7.3 * r + 1.7 * trial); };
  const Course c = load_course("embedded:gs-unsymmetric-realistic");
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> x, y;
    for (int r = 0; r <= 24; ++r) {
      y.push_back(2.5 * r);
      x.push_back(r == 0 ? 0 : 3 * std::sin(0.45 * r) + 0.3 * jitter(r + 50, trial));
    }
    DpOptions d = test::options_for(c, trial >= 4);
    if (trial % 2) d.skier.mu = 0, d.skier.k_per_m = 0;
    ASSERT_EQ(d.turn.kind, TurnModelKind::kCarve);
    d.turn.skid_smoothing = trial < 2 ? 0.01 : 0.3;
    std::vector<double> gx, gy;
    const double t = path_time_gradient(x, y, d, nullptr, gx, gy, true);
    ASSERT_TRUE(std::isfinite(t)) << trial;
    EXPECT_NEAR(t, simulate_path(x, y, d).time_s, 1e-12 * t);
    for (std::size_t r = 1; r + 1 < x.size(); ++r) {
      for (bool in_y : {false, true}) {
        const double g = (in_y ? gy : gx)[r];
        const double b = brute_derivative(x, y, d, nullptr, r, in_y);
        EXPECT_NEAR(g, b, 2e-5 * (1 + std::fabs(b)))
            << "trial " << trial << " row " << r << (in_y ? " y" : " x");
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 23 * 2);
}

TEST(Polish, MovingTheRowsIsKeptOnlyWhereItHelpsAndStaysInsideTheSlots) {
  for (const char* name : {"gs-unsymmetric", "gs-symmetric-realistic"}) {
    SCOPED_TRACE(name);
    const Course c = test::penalty_course(std::string("embedded:") + name);
    SolveOptions o;
    o.columns = 24;
    o.rows_between = 3;
    o.backend = model::Backend::kSerial;
    o.progress = false;
    o.refine.polish_rows = false;
    const model::SkiResult fixed = solve_course(c, o);
    o.refine.polish_rows = true;
    const model::SkiResult moved = solve_course(c, o);
    ASSERT_TRUE(fixed.time_s && moved.time_s);
    EXPECT_TRUE(moved.refinement.polish_rows);
    EXPECT_FALSE(fixed.refinement.polish_rows);
    // Never worse than the x-only polish; here it helps on both lines.
    EXPECT_LT(*moved.time_s, *fixed.time_s * (1 - 1e-4));
    EXPECT_LT(*moved.no_elimination.time_s, *fixed.no_elimination.time_s);
    EXPECT_TRUE(moved.refinement.passes.back().moved_rows);
    EXPECT_FALSE(fixed.refinement.passes.back().moved_rows);
    // Key rows stay where they are; between rows stay inside +-0.4 of their spacings.
    const Mesh mesh = build_mesh(c, 24, 3);
    ASSERT_EQ(moved.line.size(), mesh.rows.size());
    int off_row = 0;
    for (std::size_t r = 0; r < mesh.rows.size(); ++r) {
      const double y = moved.line[r].y, y0 = mesh.rows[r].y_m;
      if (mesh.rows[r].kind != RowKind::kBetween) {
        EXPECT_EQ(y, y0) << r;
        continue;
      }
      EXPECT_GE(y, y0 - 0.4 * (y0 - mesh.rows[r - 1].y_m) - 1e-12) << r;
      EXPECT_LE(y, y0 + 0.4 * (mesh.rows[r + 1].y_m - y0) + 1e-12) << r;
      off_row += std::fabs(y - y0) > 1e-6;
    }
    EXPECT_GT(off_row, 0);
    // The reported time is the true model's re-simulation of the reported nodes.
    std::vector<double> x, y;
    for (const auto& n : moved.line) {
      x.push_back(n.x);
      y.push_back(n.y);
    }
    const DpSolution re = simulate_path(x, y, test::options_for(c, false));
    ASSERT_TRUE(re.feasible);
    EXPECT_NEAR(re.time_s, *moved.time_s, 1e-12 * re.time_s);
  }
}

}  // namespace
}  // namespace optiline::ski
