#pragma once
/** The turn models a node's speed goes through (SKI.md section 9): the paper's penalty (eq. 29,
 *  per node, so its effect depends on the row spacing) and the mesh-free `radius` model, in which
 *  a turn costs nothing while the skis can carve it. The paper's carved turn (eqs. 2-14: the
 *  snow's reaction is normal to the velocity) loses no speed by itself; what limits it is the
 *  radius the skis can carve, R_carve = R_sidecut cos(edge angle) (D. Howe, "The New Skiing
 *  Mechanics", 2001). The FIS fixes the minimum sidecut radius of giant-slalom skis at 30 m
 *  (FIS Specifications for Alpine Competition Equipment, edition 2023/24, GS skis); at a 60 deg
 *  edge angle that is 15 m, the default minimum radius.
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

/** Which turn model applies at every node (the result's enum). */
using TurnModelKind = model::SkiTurnModel;

/** The course's (or the CLI's) turn model; eq. 29's parameters stay in TurnPenalty. */
struct TurnModel {
  TurnModelKind kind = TurnModelKind::kPenalty;
  double min_radius_m = kDefaultMinRadiusM;  ///< radius model: smallest carved radius, m (> 0)
  double max_lateral_g = 0;   ///< radius model: lateral acceleration limit, g (0: none)
  double skid_lateral_g = 0;  ///< radius model: what a turn below min_radius_m holds, g (0: stop)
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

}  // namespace optiline::ski
