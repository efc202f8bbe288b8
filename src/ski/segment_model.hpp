#pragma once
/** Segment simulation (src/ski/README.md §Segment simulation): a point mass on a straight segment
 *  of an inclined plane, zeta'' = a - k zeta'^2 (paper eq. 22). The DP treats it as a black box
 *  behind SegmentModel::simulate; the closed form is the default, an adaptive RK45 integrator of
 *  the same ODE is the swappable alternative. */
#include <memory>

#include "ski/course.hpp"

namespace optiline::ski {

/** Outcome of one segment: time (s), exit speed (m/s), and whether the end is reached. */
struct SegmentResult {
  double t_s = 0;
  double v1_mps = 0;
  bool feasible = false;  ///< false: the skier stops before the segment's end (t = +inf)
};

/** Along-segment acceleration without drag, m/s^2: g (sin(alpha) cos(beta) - mu cos(alpha)). */
double segment_acceleration(double g_mps2, double slope_deg, double mu, double cos_beta);

/** Black-box segment simulation: length l (m, > 0), acceleration a (m/s^2), drag k (1/m, >= 0),
 *  entry speed v0 (m/s, >= 0). */
class SegmentModel {
 public:
  virtual ~SegmentModel() = default;
  /** Simulates one segment. */
  virtual SegmentResult simulate(double l_m, double a_mps2, double k_per_m,
                                 double v0_mps) const noexcept = 0;
  /** Which model this is. */
  virtual SegmentModelKind kind() const noexcept = 0;
};

/** The cancellation-free closed form (accurate to ~1e-14 relative). */
SegmentResult simulate_closed(double l_m, double a_mps2, double k_per_m, double v0_mps) noexcept;

/** Adaptive Dormand-Prince RK45 on (t, v^2) as functions of arc length, relative tolerance
 *  `rel_tol`; stops are located by bisection on w = v^2 = 0. */
SegmentResult simulate_numeric(double l_m, double a_mps2, double k_per_m, double v0_mps,
                               double rel_tol = 1e-13) noexcept;

/** Per-segment constants of the closed form hoisted out of the DP's predecessor loop: one
 *  ClosedSegment per edge, evaluated for many entry speeds. */
struct ClosedSegment {
  double l_m = 0, a_mps2 = 0, k_per_m = 0;
  double e = 1;       ///< exp(-2 k l)
  double l2 = 0;      ///< -expm1(-2 k l) / k  (2 l at k = 0)
  double a_l2 = 0;    ///< a * l2
  double vt_mps = 0;  ///< terminal speed sqrt(|a| / k) (0 when k = 0 or a = 0)
  // exp(k l) is needed only by the rare position form (z >= 1/2), so closed_evaluate computes
  // it there: one libm exp fewer per segment for the path simulations of the polish.
  /** Prepares the constants of one segment. */
  static ClosedSegment make(double l_m, double a_mps2, double k_per_m) noexcept;
  /** Same result as simulate_closed(l, a, k, v0). */
  SegmentResult evaluate(double v0_mps) const noexcept;
};

/** A model object for `kind` (numeric uses its default tolerance). */
std::unique_ptr<SegmentModel> make_segment_model(SegmentModelKind kind);

}  // namespace optiline::ski
