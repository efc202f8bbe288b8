#pragma once
/** Limits of the ski engine's inputs, defined once: the course reader, the mesh builder and the
 *  optimiser facade validate against these. */

#include <cstdint>

namespace optiline::ski {

/** Nodes per row: at least 2; at most 4096 because back-pointers are uint16 (dp.cpp). */
constexpr int kMinColumns = 2;
constexpr int kMaxColumns = 4096;
/** Rows between consecutive key rows. */
constexpr int kMaxRowsBetween = 1000;
/** Back-pointer memory is R * C^2 * 4 bytes; meshes that need more are refused. */
constexpr double kMaxBackPointerBytes = 8e9;
/** Exact mode keeps every Pareto label (24 bytes) for the trace-back; a solve that makes more
 *  (2.4 GB) stops with an error. The count is not known before the solve. */
constexpr std::int64_t kMaxExactLabels = 100'000'000;
/** The carve and radius turn models' minimum radius lies in (0, kMaxMinRadiusM] m (course
 *  file and solve options alike). */
constexpr double kMaxMinRadiusM = 1000;
/** Lateral acceleration limits (max_lateral_g, skid_lateral_g) are at most kMaxLateralG g. */
constexpr double kMaxLateralG = 20;
/** The steepest traverse a course may ask for, degrees from the fall line (5.7 m across per metre
 *  down the slope): gates whose passing sides, or a gate and the start or finish, cannot be
 *  reached from each other inside the corridor at their y spacing without a flatter line are
 *  refused (course.cpp). Gravity along such a line is under a fifth of the fall line's. */
constexpr double kMaxTraverseDeg = 80;
/** Band-refinement passes after the coarse solve. */
constexpr int kMaxRefinePasses = 50;

}  // namespace optiline::ski
