#include "core/local_projection.hpp"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>

namespace optiline::core {
namespace {

GeographicLib::Geodesic earth_of(ProjectionEarth earth) {
  if (earth == ProjectionEarth::kWgs84) return GeographicLib::Geodesic::WGS84();
  return GeographicLib::Geodesic(kFaiSphereRadiusKm * 1000, 0);
}

}  // namespace

LocalProjection::LocalProjection(double lat0_deg, double lon0_deg, ProjectionEarth earth)
    : lat0_(lat0_deg), lon0_(lon0_deg), earth_(earth), proj_(earth_of(earth)) {}

LocalProjection LocalProjection::centred_on(const std::vector<double>& lat_deg,
                                            const std::vector<double>& lon_deg,
                                            ProjectionEarth earth) {
  if (lat_deg.empty() || lon_deg.empty()) return {0, 0, earth};
  const auto [la0, la1] = std::minmax_element(lat_deg.begin(), lat_deg.end());
  // Longitudes as offsets from the first one, in (-180, 180]: a track across the antimeridian
  // (179.9° E to 179.9° W) spans 0.2°, not 359.8°.
  double d0 = 0, d1 = 0;
  for (double lon : lon_deg) {
    const double d = std::remainder(lon - lon_deg.front(), 360.0);
    d0 = std::min(d0, d), d1 = std::max(d1, d);
  }
  return {0.5 * (*la0 + *la1), std::remainder(lon_deg.front() + 0.5 * (d0 + d1), 360.0), earth};
}

void LocalProjection::forward(double lat_deg, double lon_deg, double& x_km, double& y_km) const {
  double x_m = 0, y_m = 0;
  proj_.Forward(lat0_, lon0_, lat_deg, lon_deg, x_m, y_m);
  x_km = x_m / 1000;
  y_km = y_m / 1000;
}

void LocalProjection::inverse(double x_km, double y_km, double& lat_deg, double& lon_deg) const {
  proj_.Reverse(lat0_, lon0_, x_km * 1000, y_km * 1000, lat_deg, lon_deg);
}

}  // namespace optiline::core
