// The carve turn model (turn_model.hpp CarveRule; src/ski/README.md) against independent oracles:
// a constant-radius carved arc with load-dependent friction integrated in time by an adaptive
// Dormand-Prince RK45 of the continuous equations of motion (not the engine's segments or rule),
// the skid loss of one fixed smooth curve whatever the number of nodes sampling it, brute force
// over every line of tiny meshes timed by an independent re-timer, and what a node can and cannot
// do to the speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "ski/carving.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski/segment_model.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

using test::options_for;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kG = 9.81;

/** DP options of a carve-model skier without a course. */
DpOptions carve_options(double slope_deg, double mu, double k, double min_radius_m,
                        double lateral_g, double skid_mu) {
  DpOptions o;
  o.slope_deg = slope_deg;
  o.skier.mu = mu;
  o.skier.k_per_m = k;
  o.turn = TurnModel::defaults(TurnModelKind::kCarve);
  o.turn.min_radius_m = min_radius_m;
  o.turn.max_lateral_g = lateral_g;
  o.turn.skid_mu = skid_mu;
  return o;
}

/** Time to run the arc of radius r0 (from rest, the start's direction the fall line, turning
 *  towards +x) up to the turning angle th_end: adaptive Dormand-Prince RK5(4) in time (J. R.
 *  Dormand, P. J. Prince, J. Comput. Appl. Math. 6, 1980; the local error of the fifth-order
 *  solution against the embedded fourth-order one, per unit step below `tol`) of
 *  ds/dt = v, dv/dt = g sin(alpha) cos(s / r0) - mu sqrt((g cos alpha)^2 + (v^2 / r0)^2) - k v^2
 *  (the carved turn with its load on friction, Komissarov 2018). The last step is the one whose
 *  fifth-order solution lands on s = r0 th_end (secant iteration on its length). Written here,
 *  not the engine's segment integrator: the oracle shares no code with the model. */
double arc_time_rk45(double r0, double th_end, double slope_deg, double mu, double k, double tol) {
  const double al = slope_deg * M_PI / 180;
  const double gs = kG * std::sin(al), gc = kG * std::cos(al);
  struct State {
    double s, v;
  };
  auto f = [&](const State& y) {
    return State{y.v, gs * std::cos(y.s / r0) -
                          mu * std::sqrt(gc * gc + (y.v * y.v / r0) * (y.v * y.v / r0)) -
                          k * y.v * y.v};
  };
  // One Dormand-Prince step of length h from y: the fifth-order solution and the error estimate.
  auto step = [&](const State& y, double h, double& err) {
    static constexpr double a[6][6] = {
        {1.0 / 5},
        {3.0 / 40, 9.0 / 40},
        {44.0 / 45, -56.0 / 15, 32.0 / 9},
        {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
        {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
        {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784}};
    static constexpr double b5[7] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784,
                                     11.0 / 84,  0};
    static constexpr double b4[7] = {
        5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200, 187.0 / 2100, 1.0 / 40};
    State kk[7];
    kk[0] = f(y);
    for (int i = 1; i < 7; ++i) {
      State yi = y;
      for (int j = 0; j < i; ++j) {
        yi.s += h * a[i - 1][j] * kk[j].s;
        yi.v += h * a[i - 1][j] * kk[j].v;
      }
      kk[i] = f(yi);
    }
    State y5 = y, y4 = y;
    for (int i = 0; i < 7; ++i) {
      y5.s += h * b5[i] * kk[i].s;
      y5.v += h * b5[i] * kk[i].v;
      y4.s += h * b4[i] * kk[i].s;
      y4.v += h * b4[i] * kk[i].v;
    }
    err = std::max(std::fabs(y5.s - y4.s), std::fabs(y5.v - y4.v));
    return y5;
  };
  const double s_end = r0 * th_end;
  double t = 0, h = 1e-3, err = 0;
  State y{0, 0};
  while (true) {
    const State next = step(y, h, err);
    const double scale = tol * (1 + std::max(std::fabs(next.s), std::fabs(next.v)));
    if (err > scale) {  // reject: shrink (fifth-order error model, safety 0.9)
      h *= std::max(0.1, 0.9 * std::pow(scale / err, 0.2));
      continue;
    }
    if (next.s >= s_end) {
      // The step that ends on s_end: secant on its length between 0 (s = y.s) and h.
      double h0 = 0, f0 = y.s - s_end, h1 = h, f1 = next.s - s_end;
      for (int it = 0; it < 60 && std::fabs(f1) > 1e-14 * s_end && f1 != f0; ++it) {
        const double h2 = h1 - f1 * (h1 - h0) / (f1 - f0);
        h0 = h1;
        f0 = f1;
        h1 = h2;
        f1 = step(y, h1, err).s - s_end;
      }
      return t + h1;
    }
    t += h;
    y = next;
    h *= std::min(5.0, 0.9 * std::pow(scale / std::max(err, 1e-300), 0.2));
  }
}

/** The engine's time of the same arc sampled at n + 1 points (th = i th_end / n). */
double arc_time_model(double r0, double th_end, int n, const DpOptions& o) {
  std::vector<double> x, y;
  for (int i = 0; i <= n; ++i) {
    const double th = th_end * i / n;
    x.push_back(r0 * (1 - std::cos(th)));
    y.push_back(r0 * std::sin(th));
  }
  const DpSolution s = simulate_path(x, y, o);
  return s.feasible ? s.time_s : kInf;
}

TEST(CarveTurn, ConstantRadiusArcMatchesAnIndependentIntegrationWithLoadFriction) {
  // A 25 m arc (carvable: above the 15 m ski radius, no lateral limit) through 70 deg on a
  // 25 deg slope with friction and drag: the turn's load raises friction by ~20% at the end.
  constexpr double kR0 = 25, kTh = 70 * M_PI / 180, kSlope = 25, kMu = 0.1, kK = 0.003;
  const double oracle = arc_time_rk45(kR0, kTh, kSlope, kMu, kK, 1e-11);
  // The oracle itself is converged: a tolerance 100 times tighter changes nothing at 1e-10.
  EXPECT_NEAR(oracle, arc_time_rk45(kR0, kTh, kSlope, kMu, kK, 1e-13), 1e-10 * oracle);
  const DpOptions o = carve_options(kSlope, kMu, kK, 15, 0, 0.35);
  const double t100 = arc_time_model(kR0, kTh, 100, o);
  const double t400 = arc_time_model(kR0, kTh, 400, o);
  EXPECT_NEAR(t400, oracle, 1e-6 * oracle);  // measured 2.3e-7
  // It converges to the oracle from above as nodes are added (measured 8.5e-6 s at 100 nodes,
  // 1.07e-6 s at 400: between first order, the node's load taken at its entry speed, and second,
  // the chords).
  EXPECT_GT(t100, t400);
  EXPECT_GT(t400, oracle);
  EXPECT_LT(t400 - oracle, (t100 - oracle) / 6);
  // Without the load term (mu g cos alpha only, as on a straight) the time is clearly shorter:
  // the test sees the load friction.
  DpOptions no_load = o;
  no_load.turn.kind = TurnModelKind::kPenalty;  // eq. 29 with a free turn everywhere:
  no_load.penalty.upper = -1;                   // f = 1, friction mu g cos(alpha) only
  const double t_no_load = arc_time_model(kR0, kTh, 400, no_load);
  EXPECT_LT(t_no_load, oracle * (1 - 2e-3));
  // The carved arc loses nothing to skidding: the carve rule's loss is the load friction.
  const CarveRule rule = CarveRule::make(o.turn, kMu, kG, kSlope);
  const double phi = kTh / 400;
  const CarveRule::Turn t =
      rule.turn(10, std::sin(phi), std::cos(phi), std::pow(2 * kR0 * std::sin(phi), 2));
  EXPECT_EQ(t.carved, 1);
  EXPECT_EQ(t.skid_log_loss, 0);
  EXPECT_NEAR(t.kappa, 1 / kR0, 1e-12);
  EXPECT_NEAR(t.delta, phi, 1e-15);
}

/** Points of a curve that leaves a 3 m straight along direction -0.8 rad from the fall line, with
 *  curvature `kappa(s)` over 0 <= s <= `length`, and a 3 m straight tangent to its end: `cells`
 *  + 1 points equally spaced in s over the curve. Positions by the midpoint rule on about 4e5
 *  steps. */
template <class Kappa>
void sample_curve(int cells, double length, Kappa kappa, std::vector<double>& x,
                  std::vector<double>& y) {
  constexpr double kTh0 = -0.8;
  const int sub = std::max(1, 400000 / cells);
  const double ds = length / (cells * sub);
  double px = 0, py = 0, th = kTh0, s = 0;
  x.assign(1, -3 * std::sin(kTh0));
  y.assign(1, -3 * std::cos(kTh0));
  x.push_back(0);
  y.push_back(0);
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < sub; ++j) {
      const double thm = th + kappa(s + ds / 2) * ds / 2;
      px += std::sin(thm) * ds;
      py += std::cos(thm) * ds;
      th += kappa(s + ds / 2) * ds;
      s += ds;
    }
    x.push_back(px);
    y.push_back(py);
  }
  x.push_back(px + 3 * std::sin(th));
  y.push_back(py + 3 * std::cos(th));
}

/** The skid of both curves: curvature kc + (kmax - kc) sin^2(pi s / S) over S = 12 m, tighter
 *  than the ski carves except at its ends. */
constexpr double kSkidS = 12, kSkidMax = 0.2;
double skid_bump(double kc, double s) {
  return kc + (kSkidMax - kc) * std::pow(std::sin(M_PI * s / kSkidS), 2);
}

/** The skid bump straight after the straights, sampled at n + 1 points over it: the curvature
 *  jumps from 0 to kc where the skid starts (and back where it ends). */
void skid_curve(int n, double kc, std::vector<double>& x, std::vector<double>& y) {
  sample_curve(
      n, kSkidS, [kc](double s) { return skid_bump(kc, s); }, x, y);
}

/** A curve whose curvature is continuous and whose skid starts and ends smoothly: a clothoid
 *  (curvature rising linearly from 0 to kc over `clothoid` m, the path of a constant rate of
 *  edging), an arc at the ski's limit kc for `arc` m, the skid bump, the arc and the clothoid
 *  again, sampled at one spacing, S / n. */
void smooth_skid_curve(int n, double kc, double clothoid, double arc, std::vector<double>& x,
                       std::vector<double>& y) {
  const double length = 2 * clothoid + 2 * arc + kSkidS;
  const int cells = static_cast<int>(std::lround(length / (kSkidS / n)));
  auto kappa = [=](double s) {
    if (s < clothoid) return kc * s / clothoid;
    s -= clothoid;
    if (s < arc) return kc;
    s -= arc;
    if (s < kSkidS) return skid_bump(kc, s);
    s -= kSkidS;
    if (s < arc) return kc;
    s -= arc;
    return kc * std::max(0.0, 1 - s / clothoid);
  };
  sample_curve(cells, length, kappa, x, y);
}

/** Sum over the polyline's nodes of the skid's ln(v_in / v_out) at entry speed v. */
double skid_log_loss(const std::vector<double>& x, const std::vector<double>& y,
                     const CarveRule& rule, double v) {
  double sum = 0;
  for (std::size_t r = 1; r + 1 < x.size(); ++r) {
    const double dx0 = x[r] - x[r - 1], dy0 = y[r] - y[r - 1];
    const double dx1 = x[r + 1] - x[r], dy1 = y[r + 1] - y[r];
    const double l0 = std::hypot(dx0, dy0), l1 = std::hypot(dx1, dy1);
    const double ax = x[r + 1] - x[r - 1], ay = y[r + 1] - y[r - 1];
    const CarveRule::Turn t = rule.turn(v, (dx0 * dy1 - dy0 * dx1) / (l0 * l1),
                                        (dx0 * dx1 + dy0 * dy1) / (l0 * l1), ax * ax + ay * ay);
    sum += t.skid_log_loss;
  }
  return sum;
}

TEST(CarveTurn, SkidLossOfOneSmoothCurveDoesNotDependOnTheNodesSamplingIt) {
  // Break seen: the deflection taken as |s| (the sine of the turn) instead of the angle: -0.67%
  // at 10 nodes (the older curve below: -0.0072% at 100 against its 1e-5).
  TurnModel turn = TurnModel::defaults(TurnModelKind::kCarve);
  turn.max_lateral_g = 0;  // the ski's 15 m limit only: the loss is geometric
  const CarveRule rule = CarveRule::make(turn, 0.05, kG, 15);
  const double kc = 1 / 15.0;
  // The continuous value: skid_mu * integral of (kappa - kc) ds = skid_mu (kmax - kc) S / 2.
  const double exact = 0.35 * (kSkidMax - kc) * kSkidS / 2;
  std::vector<double> x, y;
  const int nodes[3] = {10, 100, 1000};
  // Clothoid and arc lengths with the curve's joints on nodes (6, 2.4) and between them.
  for (const auto& [clothoid, arc] : {std::pair{6.0, 2.4}, std::pair{5.5, 1.7}}) {
    SCOPED_TRACE(clothoid);
    double loss[3];
    for (int i = 0; i < 3; ++i) {
      smooth_skid_curve(nodes[i], kc, clothoid, arc, x, y);
      loss[i] = skid_log_loss(x, y, rule, 12);
    }
    EXPECT_NEAR(loss[2], exact, 1e-4 * exact);
    // Measured 0.0007% at 10 nodes (1.2 m apart over the 12 m skid), 0.00000% at 100.
    EXPECT_NEAR(loss[0], loss[2], 1e-3 * loss[2]);
    EXPECT_NEAR(loss[1], loss[2], 1e-3 * loss[2]);
  }
}

// Where the curvature jumps from the straight's 0 to the ski's limit at the very point where
// the skid starts (a curve that is not smooth there), a node's Menger cell straddles the jump,
// averages the curvature below the limit and misses the skid of its curved half (Jensen): a
// second-order error, 0.32% at 10 nodes, 0.0003% at 100 (src/ski/README.md §Carve model).
TEST(CarveTurn, SkidLossWhereTheCurvatureJumpsIsSecondOrderInTheSpacing) {
  TurnModel turn = TurnModel::defaults(TurnModelKind::kCarve);
  turn.max_lateral_g = 0;
  const CarveRule rule = CarveRule::make(turn, 0.05, kG, 15);
  std::vector<double> x, y;
  double loss[3];
  const int nodes[3] = {10, 100, 1000};
  for (int i = 0; i < 3; ++i) {
    skid_curve(nodes[i], 1 / 15.0, x, y);
    loss[i] = skid_log_loss(x, y, rule, 12);
  }
  const double exact = 0.35 * (kSkidMax - 1 / 15.0) * kSkidS / 2;
  EXPECT_NEAR(loss[2], exact, 1e-4 * exact);
  EXPECT_NEAR(loss[1], loss[2], 1e-5 * loss[2]);
  EXPECT_NEAR(loss[0], loss[2], 3.5e-3 * loss[2]);
  EXPECT_LT(loss[0], loss[2]);  // the straddling cell misses skid, never adds it
  // Eq. 29 on the same three samplings: its loss depends on the node count, the defect fixed.
  TurnPenalty pen;
  auto eq29_loss = [&](int n) {
    skid_curve(n, 1 / 15.0, x, y);
    double sum = 0;
    for (std::size_t r = 1; r + 1 < x.size(); ++r) {
      const double dx0 = x[r] - x[r - 1], dy0 = y[r] - y[r - 1];
      const double dx1 = x[r + 1] - x[r], dy1 = y[r + 1] - y[r];
      const double c = (dx0 * dx1 + dy0 * dy1) / (std::hypot(dx0, dy0) * std::hypot(dx1, dy1));
      sum += -std::log(std::max(turn_factor(pen, false, c), 1e-300));
    }
    return sum;
  };
  EXPECT_GT(std::fabs(eq29_loss(10) - eq29_loss(100)), 0.1 * eq29_loss(100));
}

/** Points of a corner of `corner` rad between two arcs of curvature `k_arc` (0: straights),
 *  `arm` m each, sampled every `h` m along them with a node on the corner, and a 3 m straight
 *  tangent to each end: the shape of the line where it must pass a point (a through-gate, a
 *  pole it presses against) and turns more than carving can give on the way. Exact arc
 *  positions, not the engine's geometry. */
void corner_curve(double h, double corner, double k_arc, double arm, std::vector<double>& x,
                  std::vector<double>& y) {
  const int n = static_cast<int>(std::lround(arm / h));
  double px = 0, py = 0, th = -(corner / 2 + k_arc * arm);  // symmetric about the fall line
  auto advance = [&](double ds) {  // along the arc (or straight) from (px, py) at heading th
    if (k_arc == 0) {
      px += std::sin(th) * ds;
      py += std::cos(th) * ds;
      return;
    }
    px += (std::cos(th) - std::cos(th + k_arc * ds)) / k_arc;
    py += (std::sin(th + k_arc * ds) - std::sin(th)) / k_arc;
    th += k_arc * ds;
  };
  x.assign(1, -3 * std::sin(th));
  y.assign(1, -3 * std::cos(th));
  x.push_back(0);
  y.push_back(0);
  for (int side = 0; side < 2; ++side) {
    if (side == 1) th += corner;
    for (int i = 0; i < n; ++i) {
      advance(h);
      x.push_back(px);
      y.push_back(py);
    }
  }
  x.push_back(px + 3 * std::sin(th));
  y.push_back(py + 3 * std::cos(th));
}

// A corner costs skid_mu times its angle in the continuous limit (no length to carve on). Where
// the optimal line has one (the chain of cycloids' through-gates, random course 2237's poles),
// carved arcs at the ski's radius lead into and out of it, and the model prices the corner
// within 0.55% of that at nodes 2 m apart, 0.11% at 0.5 m (the Menger cell over-carves it by
// about delta^2 / 24 of kc h): close, but the answers on rows 2 m apart still move by 0.25%, which
// is why the check escalates (src/ski/README.md §Honest convergence). Between straights the
// corner node carves kc times its cell, a first-order error (19% at 2 m, 9.8% at 1 m) no rule of
// one node's inputs removes: such a node looks like an interior node of an arc of radius h /
// delta. Break seen: the deflection taken as |s| (the sine of the turn) instead of the angle:
// -11.6% at 2 m and -8.8% at 0.5 m between the arcs.
TEST(CarveTurn, ACornerBetweenCarvedArcsCostsItsAngleWhateverTheSampling) {
  TurnModel turn = TurnModel::defaults(TurnModelKind::kCarve);
  turn.max_lateral_g = 0;  // the ski's 15 m limit only: the loss is geometric
  const CarveRule rule = CarveRule::make(turn, 0.05, kG, 15);
  const double kc = 1 / 15.0, corner = 40 * M_PI / 180, exact = 0.35 * corner;
  std::vector<double> x, y;
  const double spacing[4] = {2, 1, 0.5, 0.25};
  double between_arcs[4], between_straights[4];
  for (int i = 0; i < 4; ++i) {
    corner_curve(spacing[i], corner, kc, 6, x, y);
    between_arcs[i] = skid_log_loss(x, y, rule, 12) / exact - 1;
    corner_curve(spacing[i], corner, 0, 6, x, y);
    between_straights[i] = skid_log_loss(x, y, rule, 12) / exact - 1;
  }
  // Measured -0.55, -0.23, -0.11, -0.05%: never above the continuous value, and closing in.
  EXPECT_LT(between_arcs[0], 0);
  EXPECT_GT(between_arcs[0], -6e-3);
  EXPECT_GT(between_arcs[2], -1.5e-3);
  for (int i = 1; i < 4; ++i) {
    EXPECT_LT(between_arcs[i - 1], between_arcs[i]) << spacing[i];
    EXPECT_LE(between_arcs[i], 0) << spacing[i];
  }
  // Between straights: -19.5, -9.8, -4.9, -2.4%, halving with the spacing.
  EXPECT_LT(between_straights[0], -0.15);
  for (int i = 1; i < 4; ++i)
    EXPECT_NEAR(between_straights[i - 1] / between_straights[i], 2, 0.1) << spacing[i];
}

TEST(CarveTurn, ANodeNeverStopsTheSkierAndLosesMoreTheTighterAndFasterItIs) {
  const DpOptions o = carve_options(15, 0.05, 0.003, 15, 2.5, 0.35);
  const CarveRule rule = CarveRule::make(o.turn, 0.05, kG, 15);
  auto v_out = [&](double v, double delta, double chord_m) {
    return rule.entry_speed(v, std::sin(delta), std::cos(delta), chord_m * chord_m);
  };
  // A right-angle corner on a 1 m chord: mostly skidded, the speed falls but stays positive.
  EXPECT_GT(v_out(20, M_PI / 2, 1), 0);
  EXPECT_LT(v_out(20, M_PI / 2, 1), 20 * std::exp(-0.35 * M_PI / 2 * 0.9));
  // Straight: nothing lost.
  EXPECT_EQ(v_out(20, 0, 4), 20);
  // Tighter (shorter chord, same deflection) loses more; faster loses a larger share once the
  // lateral limit binds (v^2 / a_lat above the ski's radius).
  EXPECT_LT(v_out(20, 0.3, 2) / 20, v_out(20, 0.3, 8) / 20);
  EXPECT_LT(v_out(25, 0.3, 8) / 25, v_out(10, 0.3, 8) / 10);
  // Monotone in the entry speed at these deflections (exact mode's dominance).
  for (double v = 0.5; v < 40; v += 0.5) EXPECT_LT(v_out(v, 1.0, 3), v_out(v + 0.5, 1.0, 3));
}

/** Independent timing of a polyline under the carve model: deflection by atan2, curvature by the
 *  area formula (menger_curvature), the rule's losses per radian written out again, segments by
 *  the RK45 segment integrator. */
double oracle_time(const std::vector<double>& x, const std::vector<double>& y, const Course& c) {
  const double g = c.skier.g_mps2, alpha = c.slope_deg * M_PI / 180, gc = g * std::cos(alpha);
  const double a_lat = c.turn.max_lateral_g > 0 ? c.turn.max_lateral_g * g : kInf;
  double t = 0, v = 0;
  for (std::size_t e = 0; e + 1 < x.size(); ++e) {
    double v0 = 0;
    if (e > 0) {
      const double kappa = menger_curvature(x[e - 1], y[e - 1], x[e], y[e], x[e + 1], y[e + 1]);
      const double h0 = std::atan2(x[e] - x[e - 1], y[e] - y[e - 1]);
      const double h1 = std::atan2(x[e + 1] - x[e], y[e + 1] - y[e]);
      const double delta = std::fabs(h1 - h0);
      const double cv = c.skier.carry * v;
      const double radius_c = std::max(c.turn.min_radius_m, cv * cv / a_lat);
      const double share = kappa * radius_c <= 1 ? 1.0 : 1 / (kappa * radius_c);
      const double r_load = kappa * radius_c <= 1 ? 1 / kappa : radius_c;
      const double lateral = cv * cv / r_load;  // v^2 / R of the carved part
      const double h = lateral > 0 ? (std::sqrt(gc * gc + lateral * lateral) - gc) / lateral : 0.0;
      v0 = cv * std::exp(-(c.skier.mu * share * h + c.turn.skid_mu * (1 - share)) * delta);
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

TEST(CarveTurn, ExactModeIsTheBruteForceOptimumOnTinyMeshes) {
  std::mt19937 rng(20181203u);
  std::uniform_real_distribution<double> u(0, 1);
  int skidding = 0, feasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Course c = test::random_tiny_course(
        rng, {.step_min_m = 4, .step_span_m = 6, .through = 0, .mu_max_pct = 12, .k_max_pct = 5});
    c.turn = TurnModel::defaults(TurnModelKind::kCarve);
    c.turn.min_radius_m = 3 + 12 * u(rng);  // binding on these 4-10 m rows
    c.turn.max_lateral_g = trial % 2 ? 0.5 + 2 * u(rng) : 0;
    c.turn.skid_mu = 0.1 + 0.4 * u(rng);
    const Mesh m = build_mesh(c, 3 + trial % 2, c.gates.size() == 1 ? 1 : 0);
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
    ++feasible;
    EXPECT_NEAR(exact.time_s, best, 1e-9 * best);
    EXPECT_GE(heuristic.time_s, best * (1 - 1e-9));
    // The DP's own value is its line's re-simulation.
    EXPECT_NEAR(heuristic.time_s, simulate_line(m, options_for(c), heuristic.nodes).time_s,
                1e-12 * heuristic.time_s);
    const DpSolution free_line = solve_dp_serial(m, options_for(c, true));
    skidding += exact.time_s > free_line.time_s * (1 + 1e-6);
  }
  EXPECT_GT(feasible, 40);
  EXPECT_GT(skidding, 20);  // the turn model changes most of these answers
}

TEST(CarveTurn, NoTurnMeansNoLoss) {
  // A line straight down the fall line: the carve model equals the no-elimination time.
  const Course c = test::course_from(
      R"("slope_deg": 20, "corridor": {"x_min": -5, "x_max": 5}, "start": {"x": 0, "y": 0},
         "gates": [{"x": 0, "y": 10, "pass": "through"}, {"x": 0, "y": 20, "pass": "through"}],
         "finish": {"x_min": 0, "x_max": 0, "y": 30}, "skier": {"mu": 0.05, "k": 0.003},
         "turn": {"model": "carve"}, "mesh": {"columns": 3, "rows_between": 2})");
  const Mesh m = build_mesh(c, 3, 2);
  const DpSolution carve = solve_dp_serial(m, options_for(c));
  const DpSolution free_line = solve_dp_serial(m, options_for(c, true));
  ASSERT_TRUE(carve.feasible);
  EXPECT_EQ(carve.time_s, free_line.time_s);
}

TEST(CarveTurn, CourseFieldsAndDefaults) {
  const std::string base =
      R"("slope_deg": 15, "corridor": {"x_min": -5, "x_max": 5}, "start": {"x": 0, "y": 0},
         "finish": {"x_min": -1, "x_max": 1, "y": 20})";
  const Course dflt = parse_course("{\"format\": \"optiline-course/1\", " + base + "}", "t");
  EXPECT_EQ(dflt.turn.kind, TurnModelKind::kCarve);  // the default
  EXPECT_EQ(dflt.turn.min_radius_m, 15);
  EXPECT_EQ(dflt.turn.max_lateral_g, kDefaultCarveLateralG);
  EXPECT_EQ(dflt.turn.skid_mu, kDefaultSkidMu);
  const Course given = test::course_from(
      base +
      R"(, "turn": {"model": "carve", "min_radius_m": 12, "max_lateral_g": 0, "skid_mu": 0.5})");
  EXPECT_EQ(given.turn.min_radius_m, 12);
  EXPECT_EQ(given.turn.max_lateral_g, 0);
  EXPECT_EQ(given.turn.skid_mu, 0.5);
  EXPECT_THROW(test::course_from(base + R"(, "turn": {"model": "carve", "skid_mu": -1})"),
               core::InputError);
  EXPECT_THROW(test::course_from(base + R"(, "turn": {"model": "carve", "skid_lateral_g": 1})"),
               core::InputError);
  EXPECT_EQ(test::course_from(base + R"(, "turn": {"model": "radius"})").turn.max_lateral_g, 0);
}

}  // namespace
}  // namespace optiline::ski
