#pragma once
/** The turn models a node's speed goes through (src/ski/README.md §Turn models): the paper's
 *  penalty (eq. 29, per node, so its effect depends on the row spacing) and the mesh-free `radius`
 *  model, in which a turn costs nothing while the skis can carve it. The paper's carved turn (eqs.
 *  2-14: the snow's reaction is normal to the velocity) loses no speed by itself; what limits it is
 *  the radius the skis can carve, R_carve = R_sidecut cos(edge angle) (D. Howe, "The New Skiing
 *  Mechanics", 2001). The FIS fixes the minimum sidecut radius of giant-slalom skis at 30 m (FIS
 *  Specifications for Alpine Competition Equipment, edition 2023/24, GS skis); at a 60 deg edge
 *  angle that is 15 m, the default minimum radius.
 *
 *  RADIUS RULE at node B between A (previous row) and C (next row), every backend operation by
 *  operation (kernels/ski_dp.cl repeats it):
 *    s = uxp * uy - uyp * ux                 (sine of the turn: cross of the unit directions)
 *    dax = xC - xA, day = yC - yA, chord2 = dax * dax + day * day
 *    carved = s * s * q <= chord2            (q = 4 R_min^2: Menger radius |AC| / (2|s|) >= R_min)
 *    den = 2 * |s|, R = den > 0 ? sqrt(chord2) / den : +inf
 *    a = carved ? a_carved : a_skid;  cap = sqrt(a * R);  v0 = min(carry V, cap)
 *  a_carved = max_lateral_g g (+inf without a limit): the athlete's lateral acceleration,
 *  R >= v^2 / a_lat, so a faster turn is skidded down to the speed the radius holds.
 *  a_skid = skid_lateral_g g for a turn tighter than R_min (a skidded turn holds only that), or 0
 *  without one: the skier stops there, as eq. 29 makes the skier stop below `lower`, so the
 *  mesh's search space stays connected on coarse meshes while no converged line keeps such a
 *  node. The rule is a pointwise speed cap of the local radius, which converges as the mesh
 *  refines: the answer is mesh-independent (tested). v0 is non-decreasing in V, so exact mode's
 *  dominance argument (dp.hpp) holds. */
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/ski_kinds.hpp"

namespace optiline::ski {

/** Sidecut radius of a giant-slalom ski at the FIS minimum, m. */
constexpr double kFisGsSidecutRadiusM = 30;
/** Largest edge angle assumed for carving, degrees (R_carve = 30 m * cos 60 deg = 15 m). */
constexpr double kCarveEdgeAngleDeg = 60;
/** cos(kCarveEdgeAngleDeg), exactly 1/2 (std::cos of the rounded angle gives 0.5000000000000001).
 */
constexpr double kCarveEdgeAngleCos = 0.5;
/** The default minimum carving radius, m: the FIS GS sidecut radius at the 60 deg edge angle. */
constexpr double kDefaultMinRadiusM = kFisGsSidecutRadiusM * kCarveEdgeAngleCos;

/** The carve model's default lateral acceleration limit of the athlete, g (src/ski/README.md,
 *  "Carve model": an assumption of the order of the loads measured in giant slalom). */
constexpr double kDefaultCarveLateralG = 2.5;
/** The carve model's default skid coefficient: braking over lateral force of a skidding ski
 *  (tan of a 19 deg skid angle; src/ski/README.md). */
constexpr double kDefaultSkidMu = 0.35;

/** Which turn model applies at every node (the result's enum). */
using TurnModelKind = model::SkiTurnModel;

/** The course's (or the CLI's) turn model; eq. 29's parameters stay in TurnPenalty. */
struct TurnModel {
  /** Penalty for a TurnModel built in code (the engine's tests); a course's default is
   *  TurnModel::defaults(kCarve) (Course::turn). */
  TurnModelKind kind = TurnModelKind::kPenalty;
  double min_radius_m = kDefaultMinRadiusM;  ///< radius, carve: smallest carved radius, m (> 0)
  /** radius: lateral acceleration limit, g (0: none); carve: the same (R >= v^2 / a). */
  double max_lateral_g = 0;
  double skid_lateral_g = 0;        ///< radius model: what a turn below min_radius_m holds, g
  double skid_mu = kDefaultSkidMu;  ///< carve model: braking / lateral force of a skid (>= 0)
  /** Carve model, the polish's smooth surrogate only (never a course's or a DP's): the width of
   *  the rounded kinks, relative to 1 / min_radius_m; 0 is the model itself. */
  double skid_smoothing = 0;

  /** The defaults of `kind` (the carve model has a lateral limit, the radius model none). */
  static TurnModel defaults(TurnModelKind kind) noexcept {
    TurnModel t;
    t.kind = kind;
    if (kind == TurnModelKind::kCarve) t.max_lateral_g = kDefaultCarveLateralG;
    return t;
  }
};

/** The radius rule's constants, computed once per solve (every backend gets these bits). */
struct RadiusRule {
  double q = 0;         ///< 4 R_min^2, m^2
  double a_carved = 0;  ///< lateral acceleration limit of a carved turn, m/s^2 (+inf: none)
  double a_skid = 0;    ///< of a turn below R_min, m/s^2 (0: the skier stops)

  /** The constants for `turn` under gravity `g_mps2`. */
  static RadiusRule make(const TurnModel& turn, double g_mps2) noexcept {
    RadiusRule r;
    r.q = 4 * turn.min_radius_m * turn.min_radius_m;
    r.a_carved = turn.max_lateral_g > 0 ? turn.max_lateral_g * g_mps2
                                        : std::numeric_limits<double>::infinity();
    r.a_skid = turn.skid_lateral_g * g_mps2;
    return r;
  }

  /** Speed leaving node B, m/s, from the speed `cv` = carry V arriving (the rule above). */
  [[gnu::always_inline]] inline double entry_speed(double cv, double s,
                                                   double chord2) const noexcept {
    const bool carved = s * s * q <= chord2;
    const double den = 2 * std::fabs(s);
    const double radius =
        den > 0 ? std::sqrt(chord2) / den : std::numeric_limits<double>::infinity();
    const double a = carved ? a_carved : a_skid;
    const double cap = std::sqrt(a * radius);
    return cv < cap ? cv : cap;
  }

  /** The rule at B from the three points and the unit directions of AB (uxp, uyp) and BC. */
  double entry_speed(double cv, double uxp, double uyp, double ux, double uy, double xa, double ya,
                     double xc, double yc) const noexcept {
    const double dax = xc - xa, day = yc - ya;
    return entry_speed(cv, uxp * uy - uyp * ux, dax * dax + day * day);
  }
};

/** The carve model (src/ski/README.md §Carve model), one node's turn, every backend operation by
 *  operation (kernels/ski_dp.cl, carve_entry, repeats it). At node B between A and C, with s and
 *  c the cross and dot products of the unit directions of AB and BC and chord2 = |AC|^2:
 *    delta = 2 atan(|s| / (1 + c))          (the deflection, rad; |s| / (1 + c) = tan(delta / 2))
 *    kappa = 2 |s| / sqrt(chord2)           (the Menger curvature, 1/m)
 *    w = cv^2,  kc = min(1 / R_ski, a_lat / w)   (the curvature the ski can carve at speed cv)
 *    excess = kappa > kc ? kappa - kc : 0,  share = kappa > 0 ? excess / kappa : 0
 *    f = 1 - share                            (the share of delta that is carved)
 *    kl = kappa - excess                      (the curvature of the carved part, min(kappa, kc))
 *    h = w kl / (sqrt(G^2 + (w kl)^2) + G)    (G = g cos(alpha))
 *    v0 = cv exp(-(mu f h delta + mu_s share delta))
 *  The carved part: the snow's reaction is normal to the velocity, but the turn's load raises the
 *  normal force to m sqrt(G^2 + (v^2 kl)^2) (O. Komissarov, "Modelling of carving turns in alpine
 *  skiing", 2018, arXiv:1812.02539), so friction removes mu (N/m - G) per metre beyond the
 *  segments' mu G, i.e. d(ln v)/d(delta) = -mu h per radian of a turn of curvature kl. The skidded
 *  part (delta beyond what carving at kc gives) costs d(ln v)/d(delta) = -mu_s per radian: the
 *  snow's reaction on a skidding ski brakes by mu_s times the lateral force that turns the skier
 *  (the belt-friction law of a point mass forced round a curve). Both are losses per radian of
 *  deflection, so a smooth curve loses the same whatever the number of nodes that sample it, and
 *  v0 > 0 whenever cv > 0: no node stops the skier. atan and exp are evaluated by carve_atan and
 *  carve_exp_neg (fixed sequences of square roots, divisions, multiplications and additions, the
 *  same in every backend, and vectorisable in the DP's loop). */
struct CarveRule {
  double k_ski = 0;      ///< 1 / R_ski, 1/m
  double a_lat = 0;      ///< lateral acceleration limit, m/s^2 (+inf: none)
  double mu = 0;         ///< snow friction coefficient of the skier
  double g_cos = 0;      ///< g cos(alpha), m/s^2
  double skid_mu = 0;    ///< braking over lateral force of a skid
  double smoothing = 0;  ///< the polish's surrogate only (turn<true>): kink width / (1 / R_ski)

  /** The constants for `turn`, friction `mu`, gravity `g_mps2` on a slope of `slope_deg`. */
  static CarveRule make(const TurnModel& turn, double mu, double g_mps2,
                        double slope_deg) noexcept {
    CarveRule r;
    r.k_ski = 1 / turn.min_radius_m;
    r.a_lat = turn.max_lateral_g > 0 ? turn.max_lateral_g * g_mps2
                                     : std::numeric_limits<double>::infinity();
    r.mu = mu;
    r.g_cos = g_mps2 * std::cos(slope_deg * (M_PI / 180.0));
    r.skid_mu = turn.skid_mu;
    r.smoothing = turn.skid_smoothing;
    return r;
  }

  /** Which part of a node's turn is carved, and its parameters. */
  struct Turn {
    double delta = 0;          ///< deflection, rad
    double kappa = 0;          ///< Menger curvature, 1/m
    double kc = 0;             ///< carvable curvature at the entry speed, 1/m
    double carved = 1;         ///< share of delta carved (1: the whole turn)
    double log_loss = 0;       ///< ln(cv / v0)
    double skid_log_loss = 0;  ///< the skid's part of log_loss
  };

  /** atan(t) for t in [0, 1], to about 1e-15 (range-halved series: atan t = 2 atan(t / (1 +
   *  sqrt(1 + t^2))), twice, then the odd Taylor series to t^23), in plain operations. */
  [[gnu::always_inline]] static inline double carve_atan(double t) noexcept {
    const double t1 = t / (1 + std::sqrt(1 + t * t));
    const double t2 = t1 / (1 + std::sqrt(1 + t1 * t1));
    const double z = t2 * t2;
    double p = -1.0 / 23;
    p = p * z + 1.0 / 21;
    p = p * z - 1.0 / 19;
    p = p * z + 1.0 / 17;
    p = p * z - 1.0 / 15;
    p = p * z + 1.0 / 13;
    p = p * z - 1.0 / 11;
    p = p * z + 1.0 / 9;
    p = p * z - 1.0 / 7;
    p = p * z + 1.0 / 5;
    p = p * z - 1.0 / 3;
    p = p * z + 1;
    return 4 * t2 * p;
  }

  /** exp(-x) for x >= 0 in plain multiplications and additions (so the DP's loop vectorises):
   *  exp(-x / 64) by its Taylor series to degree 12, squared six times; relative error about
   *  1e-15 for x <= 16 (a loss of 16 is a speed factor of 1e-7). */
  [[gnu::always_inline]] static inline double carve_exp_neg(double x) noexcept {
    const double y = -x * (1.0 / 64);
    double p = 1.0 / 479001600;
    p = p * y + 1.0 / 39916800;
    p = p * y + 1.0 / 3628800;
    p = p * y + 1.0 / 362880;
    p = p * y + 1.0 / 40320;
    p = p * y + 1.0 / 5040;
    p = p * y + 1.0 / 720;
    p = p * y + 1.0 / 120;
    p = p * y + 1.0 / 24;
    p = p * y + 1.0 / 6;
    p = p * y + 0.5;
    p = p * y + 1;
    p = p * y + 1;
    p *= p;
    p *= p;
    p *= p;
    p *= p;
    p *= p;
    p *= p;
    return p;
  }

  /** The turn at a node (the rule above) entered at speed cv. kSmooth: the polish's surrogate,
   *  the kinks min(1 / R_ski, a_lat / w) and max(kappa - kc, 0) rounded over `smoothing` times
   *  1 / R_ski (hyperbolas; 0 at kappa = 0, so a straight node still loses nothing). */
  template <bool kSmooth = false>
  [[gnu::always_inline]] inline Turn turn(double cv, double s, double c,
                                          double chord2) const noexcept {
    Turn t;
    const double as = std::fabs(s);
    t.delta = 2 * carve_atan(as / (1 + c));
    t.kappa = 2 * as / std::sqrt(chord2);
    const double w = cv * cv;
    const double kl_lat = a_lat / w;
    double excess;  // curvature beyond what the ski carves, 1/m
    if constexpr (kSmooth) {
      const double e2 = smoothing * smoothing * k_ski * k_ski;
      const double d = kl_lat - k_ski;
      t.kc = std::isfinite(kl_lat) ? 0.5 * (kl_lat + k_ski - std::sqrt(d * d + e2)) : k_ski;
      const double x = t.kappa - t.kc;
      excess = 0.5 * (x + std::sqrt(x * x + e2)) - 0.5 * (-t.kc + std::sqrt(t.kc * t.kc + e2));
    } else {
      t.kc = kl_lat < k_ski ? kl_lat : k_ski;
      excess = t.kappa > t.kc ? t.kappa - t.kc : 0.0;
    }
    const double share = t.kappa > 0 ? excess / t.kappa : 0.0;  // skidded share of delta
    t.carved = 1 - share;
    const double kl = t.kappa - excess;  // curvature of the carved part: min(kappa, kc)
    const double wk = w * kl;
    const double h = wk / (std::sqrt(g_cos * g_cos + wk * wk) + g_cos);
    t.skid_log_loss = skid_mu * share * t.delta;
    t.log_loss = mu * t.carved * h * t.delta + t.skid_log_loss;
    return t;
  }

  /** Speed leaving node B, m/s, from the speed `cv` = carry V arriving (the rule above). */
  [[gnu::always_inline]] inline double entry_speed(double cv, double s, double c,
                                                   double chord2) const noexcept {
    return cv * carve_exp_neg(turn(cv, s, c, chord2).log_loss);
  }

  /** The same through the surrogate when `smoothing` > 0 (the polish), else the rule. */
  double entry_speed_any(double cv, double s, double c, double chord2) const noexcept {
    return cv * carve_exp_neg(smoothing > 0 ? turn<true>(cv, s, c, chord2).log_loss
                                            : turn(cv, s, c, chord2).log_loss);
  }

  /** The rule at B from the three points and the unit directions of AB (uxp, uyp) and BC. */
  double entry_speed(double cv, double uxp, double uyp, double ux, double uy, double xa, double ya,
                     double xc, double yc) const noexcept {
    const double dax = xc - xa, day = yc - ya;
    return entry_speed_any(cv, uxp * uy - uyp * ux, uxp * ux + uyp * uy, dax * dax + day * day);
  }
};

}  // namespace optiline::ski
