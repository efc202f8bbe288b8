#pragma once
/** The skier physics every backend shares (src/ski/README.md §Segment simulation, paper eqs. 22,
 *  27, 29): the along-segment acceleration and the constants the DP loops need, computed once here
 *  so that the serial engine, exact mode, the line re-simulation and the OpenCL host (which hands
 *  these values to the kernel) see the same bits. */
#include <cmath>

#include "ski/course.hpp"

namespace optiline::ski {

/** Constants of the segment ODE for one course and skier. */
struct SkierPhysics {
  double g_sin_alpha = 0;     ///< g sin(alpha), m/s^2
  double g_mu_cos_alpha = 0;  ///< g mu cos(alpha), m/s^2
  double k_per_m = 0;         ///< drag over mass, 1/m
  double carry = 1;           ///< speed factor kept across a node (eq. 27)

  /** Along-segment acceleration without drag, m/s^2, for a segment with cos(beta) = uy. */
  double acceleration(double cos_beta) const noexcept {
    return g_sin_alpha * cos_beta - g_mu_cos_alpha;
  }

  /** The constants for slope `slope_deg` (degrees) and `skier`. */
  static SkierPhysics make(double slope_deg, const Skier& skier) noexcept {
    const double alpha = slope_deg * (M_PI / 180.0);
    SkierPhysics p;
    p.g_sin_alpha = skier.g_mps2 * std::sin(alpha);
    p.g_mu_cos_alpha = skier.g_mps2 * skier.mu * std::cos(alpha);
    p.k_per_m = skier.k_per_m;
    p.carry = skier.carry;
    return p;
  }
};

/** The eq. 29 power as a small integer 1..8 (evaluated by repeated multiplication in every
 *  backend), or -1 when it is not one (evaluated by pow()). */
inline int integer_power(const TurnPenalty& penalty) noexcept {
  const double p = penalty.power;
  return (p >= 1 && p <= 8 && p == std::floor(p)) ? static_cast<int>(p) : -1;
}

}  // namespace optiline::ski
