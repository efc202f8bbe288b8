// A run's altitudes against the course's ground (surface_check.hpp).
#include "coach/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/log.hpp"
#include "ski/surface.hpp"

namespace optiline::coach {

std::optional<double> ground_height_m(const ski::Course& course, double x_m, double y_m) {
  if (course.surface) return course.surface->base_m() + course.surface->at(x_m, y_m).z_m;
  if (!course.geo || !course.geo->alt_given) return std::nullopt;
  // Course y lies on the plane: the drop below the start is y sin(alpha) (course_geo.hpp).
  return course.geo->alt_m - y_m * std::sin(course.slope_deg * (M_PI / 180));
}

std::optional<double> median_altitude_offset_m(const ski::Course& course, const RunTrack& run) {
  std::vector<double> offsets;
  for (const RunFix& f : run.fixes) {
    if (!std::isfinite(f.alt_m)) continue;
    const std::optional<double> ground = ground_height_m(course, f.x_m, f.y_m);
    if (!ground) return std::nullopt;
    offsets.push_back(f.alt_m - *ground);
  }
  if (offsets.empty()) return std::nullopt;
  const std::size_t mid = offsets.size() / 2;
  std::nth_element(offsets.begin(), offsets.begin() + static_cast<long>(mid), offsets.end());
  const double upper = offsets[mid];
  if (offsets.size() % 2 == 1) return upper;
  const double lower = *std::max_element(offsets.begin(), offsets.begin() + static_cast<long>(mid));
  return 0.5 * (lower + upper);
}

std::string check_run_altitudes(const ski::Course& course, const RunTrack& run) {
  const std::optional<double> offset = median_altitude_offset_m(course, run);
  if (!offset || std::abs(*offset) <= kMaxAltitudeOffsetM) return "";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s: the run's altitudes lie %+.0f m (median) from the course's %s under it, more "
                "than %.0f m: the wrong course, the wrong vertical datum or barometric drift",
                run.source.c_str(), *offset, course.surface ? "terrain" : "slope plane",
                kMaxAltitudeOffsetM);
  core::warn(buf);
  return buf;
}

}  // namespace optiline::coach
