#pragma once
/** A course on the earth (src/ski/README.md §On the earth): course coordinates (x across the slope,
 *  y down the fall line, both on the inclined plane) to and from WGS84 positions, through
 *  GeographicLib's LocalCartesian (east-north-up about the start). A horizontal distance d down the
 *  fall line is y = d / cos(slope): course y is measured on the slope. */
#include <GeographicLib/LocalCartesian.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ski/course.hpp"

namespace optiline::ski {

/** A position in course coordinates, and how far it lies horizontally from the origin. */
struct CoursePoint {
  double x_m = 0;           ///< across the slope, m (+: the skier's right)
  double y_m = 0;           ///< down the fall line on the slope, m
  double horizontal_m = 0;  ///< horizontal distance from the course origin, m
};

/** The mapping between WGS84 and course coordinates of one placed course. */
class CourseProjection {
 public:
  /** Projection of a course placed by `frame` on a slope of `slope_deg`. */
  CourseProjection(const GeoFrame& frame, double slope_deg);
  /** Course coordinates of a position (altitude: m, used by the ENU conversion only). */
  CoursePoint to_course(double lat_deg, double lon_deg, double alt_m) const;
  /** The position of a course point on the slope plane: lat, lon (deg) and altitude (m). */
  void to_geo(double x_m, double y_m, double& lat_deg, double& lon_deg, double& alt_m) const;

 private:
  GeographicLib::LocalCartesian enu_;
  double sin_b_ = 0, cos_b_ = 1, cos_slope_ = 1, tan_slope_ = 0;
};

/** A surveyed position: the start, a gate's pole or the finish line's middle. */
struct SurveyPoint {
  double lat_deg = 0, lon_deg = 0;
  std::optional<double> alt_m;  ///< altitude, m, when surveyed
};

/** The frame fitted to a surveyed course and the points in course coordinates. */
struct SurveyFit {
  GeoFrame frame;
  double slope_deg = 0;             ///< fitted from the altitudes, else the given slope
  std::vector<CoursePoint> points;  ///< the surveyed points in course coordinates
};

/** Fits the frame to surveyed points (the first is the start, the last the finish): origin at
 *  the start, the fall line's bearing from the start to the finish; when every point has an
 *  altitude (three or more points) the slope is the least-squares line of altitude against
 *  horizontal distance down the fall line, with each point's altitude residual (a cross-slope
 *  tilt shows there); otherwise the slope is `slope_deg`. On failure `error` says why (empty on
 *  success) so the caller can name the field. */
SurveyFit fit_survey(const std::vector<SurveyPoint>& points, std::optional<double> slope_deg,
                     std::string& error);

}  // namespace optiline::ski
