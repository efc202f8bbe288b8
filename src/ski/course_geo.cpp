// A course on the earth (src/ski/README.md §On the earth). East-north-up coordinates come from
// GeographicLib's LocalCartesian about the start; the fall line's bearing b (clockwise from north)
// turns them into course coordinates: horizontal distance down the fall line d = e sin b + n cos b,
// across to the skier's right x = e cos b - n sin b (bearing + 90 deg), and y = d / cos(slope)
// because course y lies on the inclined plane.
#include "ski/course_geo.hpp"

#include <cmath>

namespace optiline::ski {
namespace {
constexpr double kDeg = M_PI / 180;
}  // namespace

CourseProjection::CourseProjection(const GeoFrame& frame, double slope_deg)
    : enu_(frame.lat_deg, frame.lon_deg, frame.alt_m) {
  sin_b_ = std::sin(frame.bearing_deg * kDeg);
  cos_b_ = std::cos(frame.bearing_deg * kDeg);
  cos_slope_ = std::cos(slope_deg * kDeg);
  tan_slope_ = std::tan(slope_deg * kDeg);
}

CoursePoint CourseProjection::to_course(double lat_deg, double lon_deg, double alt_m) const {
  double e = 0, n = 0, u = 0;
  enu_.Forward(lat_deg, lon_deg, alt_m, e, n, u);
  const double d = e * sin_b_ + n * cos_b_;
  CoursePoint p;
  p.x_m = e * cos_b_ - n * sin_b_;
  p.y_m = d / cos_slope_;
  p.horizontal_m = std::hypot(e, n);
  return p;
}

void CourseProjection::to_geo(double x_m, double y_m, double& lat_deg, double& lon_deg,
                              double& alt_m) const {
  const double d = y_m * cos_slope_;
  const double e = d * sin_b_ + x_m * cos_b_;
  const double n = d * cos_b_ - x_m * sin_b_;
  const double u = -d * tan_slope_;
  enu_.Reverse(e, n, u, lat_deg, lon_deg, alt_m);
}

SurveyFit fit_survey(const std::vector<SurveyPoint>& pts, std::optional<double> slope_deg,
                     std::string& error) {
  SurveyFit fit;
  error.clear();
  if (pts.size() < 2) {
    error = "a surveyed course needs at least a start and a finish";
    return fit;
  }
  bool all_alt = true;
  for (const auto& p : pts) all_alt = all_alt && p.alt_m.has_value();
  GeoFrame& f = fit.frame;
  f.lat_deg = pts.front().lat_deg;
  f.lon_deg = pts.front().lon_deg;
  f.alt_m = all_alt ? *pts.front().alt_m : 0;
  f.alt_given = all_alt;
  f.fitted = true;
  f.points = static_cast<int>(pts.size());
  const GeographicLib::LocalCartesian enu(f.lat_deg, f.lon_deg, f.alt_m);
  std::vector<double> e(pts.size()), n(pts.size()), u(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    enu.Forward(pts[i].lat_deg, pts[i].lon_deg, all_alt ? *pts[i].alt_m : f.alt_m, e[i], n[i],
                u[i]);
  }
  // The fall line runs from the start to the finish: gates set in a corridor a few metres wide
  // cannot fix a cross-slope tilt (a 0.5 m altitude error over a 4 m lever turns a plane fit by
  // degrees), while start to finish is the longest baseline there is.
  if (!(std::hypot(e.back(), n.back()) > 1)) {
    error = "the finish lies within 1 m of the start: no fall line";
    return fit;
  }
  f.bearing_deg = std::atan2(e.back(), n.back()) / kDeg;
  const double sb = e.back() / std::hypot(e.back(), n.back());
  const double cb = n.back() / std::hypot(e.back(), n.back());
  if (all_alt && pts.size() >= 3) {
    // Least squares u = c0 + c1 d over the horizontal distance d down the fall line.
    double sd = 0, sdd = 0, su = 0, sdu = 0;
    const double m = static_cast<double>(pts.size());
    std::vector<double> d(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      d[i] = e[i] * sb + n[i] * cb;
      sd += d[i];
      sdd += d[i] * d[i];
      su += u[i];
      sdu += d[i] * u[i];
    }
    const double c1 = (m * sdu - sd * su) / (m * sdd - sd * sd);
    const double c0 = (su - c1 * sd) / m;
    if (!(c1 < -1e-6)) {
      error = "the surveyed altitudes do not fall from the start to the finish";
      return fit;
    }
    fit.slope_deg = std::atan(-c1) / kDeg;
    double sum2 = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double res = u[i] - (c0 + c1 * d[i]);
      f.residuals_m.push_back(res);
      sum2 += res * res;
    }
    f.residual_rms_m = std::sqrt(sum2 / m);
  } else {
    if (!slope_deg) {
      error =
          "slope_deg is needed unless every surveyed point has an altitude (at least a "
          "start, one gate and a finish)";
      return fit;
    }
    fit.slope_deg = *slope_deg;
  }
  if (f.bearing_deg < 0) f.bearing_deg += 360;
  const CourseProjection proj(f, fit.slope_deg);
  for (const auto& p : pts) {
    fit.points.push_back(proj.to_course(p.lat_deg, p.lon_deg, p.alt_m.value_or(f.alt_m)));
  }
  return fit;
}

}  // namespace optiline::ski
