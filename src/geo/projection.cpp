#include "geo/projection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace optiline::geo {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}  // namespace

LocalProjection::LocalProjection(LatLon centre) noexcept
    : centre_(centre),
      sin_lat0_(std::sin(centre.lat_deg * kRadPerDeg)),
      cos_lat0_(std::cos(centre.lat_deg * kRadPerDeg)) {}

PlaneXY LocalProjection::forward(LatLon p) const noexcept {
  // Snyder, "Map Projections: A Working Manual" (USGS 1987), azimuthal equidistant, eq. 25-2..4.
  const double phi = p.lat_deg * kRadPerDeg;
  const double dlon = (p.lon_deg - centre_.lon_deg) * kRadPerDeg;
  const double cos_c =
      std::clamp(sin_lat0_ * std::sin(phi) + cos_lat0_ * std::cos(phi) * std::cos(dlon), -1.0, 1.0);
  const double c = std::acos(cos_c);
  // k = c / sin c tends to 1 at the centre; the series avoids 0/0.
  const double k = c < 1e-6 ? 1.0 + c * c / 6.0 : c / std::sin(c);
  const double x = k * std::cos(phi) * std::sin(dlon);
  const double y = k * (cos_lat0_ * std::sin(phi) - sin_lat0_ * std::cos(phi) * std::cos(dlon));
  return {x * kFaiEarthRadiusKm, y * kFaiEarthRadiusKm};
}

LatLon LocalProjection::inverse(PlaneXY q) const noexcept {
  const double rho = std::hypot(q.x_km, q.y_km);
  if (rho < 1e-12) return centre_;
  const double bearing_deg = std::atan2(q.x_km, q.y_km) / kRadPerDeg;
  return sphere_destination(centre_, bearing_deg, rho);
}

}  // namespace optiline::geo
