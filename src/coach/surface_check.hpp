#pragma once
/** A run's recorded altitudes against the course's ground (src/ski/README.md §Terrain): the
 *  terrain under each fix on a terrain course, the plane through the start's altitude on a plane
 *  course placed with one. A median offset beyond kMaxAltitudeOffsetM means the wrong course, the
 *  wrong vertical datum or a drifting barometer (issues 26, 27). */
#include <optional>
#include <string>

#include "coach/run_track.hpp"
#include "ski/course.hpp"

namespace optiline::coach {

/** Largest median offset of a run's altitudes from the course's ground before a warning, m. */
inline constexpr double kMaxAltitudeOffsetM = 30;

/** The ground's height under course point (x, y), m in the course's vertical datum: the terrain,
 *  or the plane through the start's altitude; none for a plane course without an altitude. */
std::optional<double> ground_height_m(const ski::Course& course, double x_m, double y_m);

/** Median of (fix altitude - ground height) over the run's fixes that have an altitude; none
 *  when no fix has one or the course has no ground height. */
std::optional<double> median_altitude_offset_m(const ski::Course& course, const RunTrack& run);

/** The warning for a run whose median offset exceeds kMaxAltitudeOffsetM (empty otherwise),
 *  also given to core::warn. The run analysis calls this once per run it reads. */
std::string check_run_altitudes(const ski::Course& course, const RunTrack& run);

}  // namespace optiline::coach
