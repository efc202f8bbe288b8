#include "render/local_projection.hpp"

#include <algorithm>
#include <cmath>

#include "render/cairo/draw.hpp"

namespace optiline::render {
namespace {
constexpr double kEarthRadiusKm = 6371.0;
constexpr double kDeg = M_PI / 180.0;
}  // namespace

LocalProjection::LocalProjection(double lat0_deg, double lon0_deg)
    : lat0_(lat0_deg),
      lon0_(lon0_deg),
      sin0_(std::sin(lat0_deg * kDeg)),
      cos0_(std::cos(lat0_deg * kDeg)) {}

LocalProjection LocalProjection::centred_on(const std::vector<double>& lat_deg,
                                            const std::vector<double>& lon_deg) {
  if (lat_deg.empty() || lon_deg.empty()) return {0, 0};
  const auto [la0, la1] = std::minmax_element(lat_deg.begin(), lat_deg.end());
  // Longitudes as offsets from the first one, in (-180, 180]: a track across the antimeridian
  // (179.9° E to 179.9° W) spans 0.2°, not 359.8°.
  double d0 = 0, d1 = 0;
  for (double lon : lon_deg) {
    const double d = std::remainder(lon - lon_deg.front(), 360.0);
    d0 = std::min(d0, d), d1 = std::max(d1, d);
  }
  return {0.5 * (*la0 + *la1), std::remainder(lon_deg.front() + 0.5 * (d0 + d1), 360.0)};
}

void LocalProjection::forward(double lat_deg, double lon_deg, double& x_km, double& y_km) const {
  const double phi = lat_deg * kDeg, dl = (lon_deg - lon0_) * kDeg;
  const double sp = std::sin(phi), cp = std::cos(phi), cd = std::cos(dl);
  const double cos_c = std::clamp(sin0_ * sp + cos0_ * cp * cd, -1.0, 1.0);
  const double c = std::acos(cos_c);
  // k = c / sin(c), with its limit 1 at the centre.
  const double k = c < 1e-9 ? 1.0 : c / std::sin(c);
  x_km = kEarthRadiusKm * k * cp * std::sin(dl);
  y_km = kEarthRadiusKm * k * (cos0_ * sp - sin0_ * cp * cd);
}

std::string LocalProjection::name() const {
  return "azimuthal equidistant, centre " + fmt(std::abs(lat0_), 3) +
         (lat0_ >= 0 ? "° N " : "° S ") + fmt(std::abs(lon0_), 3) + (lon0_ >= 0 ? "° E" : "° W") +
         ", sphere R 6371 km";
}

}  // namespace optiline::render
