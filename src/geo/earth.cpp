#include "geo/earth.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace optiline::geo {
namespace {}  // namespace

LatTrig lat_trig(double lat_deg) noexcept {
  const double phi = lat_deg * kRadPerDeg;
  return {std::sin(phi), std::cos(phi)};
}

double sphere_distance_km(LatLon a, LatLon b) noexcept {
  return sphere_distance_km(a, b, std::cos(a.lat_deg * kRadPerDeg),
                            std::cos(b.lat_deg * kRadPerDeg));
}

double sphere_distance_km(LatLon a, LatLon b, double cos_lat_a, double cos_lat_b) noexcept {
  // Haversine, h = hav(central angle). Evaluated as 2 atan2(sqrt h, sqrt(1 - h)) with 1 - h from
  // the identity cos(p1) cos(p2) = cos^2(dp/2) - sin^2(sp/2), a sum of squares: this keeps full
  // precision near antipodes too, where asin(sqrt h) would lose half the digits.
  const double s_dlat = std::sin((b.lat_deg - a.lat_deg) * kRadPerDeg / 2);
  const double c_dlat = std::cos((b.lat_deg - a.lat_deg) * kRadPerDeg / 2);
  const double s_slat = std::sin((b.lat_deg + a.lat_deg) * kRadPerDeg / 2);
  const double s_dlon = std::sin((b.lon_deg - a.lon_deg) * kRadPerDeg / 2);
  const double c_dlon = std::cos((b.lon_deg - a.lon_deg) * kRadPerDeg / 2);
  const double h = s_dlat * s_dlat + cos_lat_a * cos_lat_b * s_dlon * s_dlon;
  const double one_minus_h = c_dlat * c_dlat * c_dlon * c_dlon + s_slat * s_slat * s_dlon * s_dlon;
  return 2 * kFaiEarthRadiusKm * std::atan2(std::sqrt(h), std::sqrt(one_minus_h));
}

double wgs84_distance_km(LatLon a, LatLon b) {
  double s12_m = 0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12_m);
  return s12_m / 1000.0;
}

double distance_km(EarthModel model, LatLon a, LatLon b) {
  return model == EarthModel::kWgs84 ? wgs84_distance_km(a, b) : sphere_distance_km(a, b);
}

double sphere_bearing_deg(LatLon a, LatLon b) noexcept {
  return sphere_bearing_deg(a, b, lat_trig(a.lat_deg), lat_trig(b.lat_deg));
}

double sphere_bearing_deg(LatLon a, LatLon b, const LatTrig& ta, const LatTrig& tb) noexcept {
  const double dlon = (b.lon_deg - a.lon_deg) * kRadPerDeg;
  const double y = std::sin(dlon) * tb.cos_lat;
  const double x = ta.cos_lat * tb.sin_lat - ta.sin_lat * tb.cos_lat * std::cos(dlon);
  double deg = std::atan2(y, x) / kRadPerDeg;
  if (deg < 0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;
}

LatLon sphere_destination(LatLon a, double bearing_deg, double distance_km) noexcept {
  const double delta = distance_km / kFaiEarthRadiusKm;
  const double theta = bearing_deg * kRadPerDeg;
  const double phi1 = a.lat_deg * kRadPerDeg, lambda1 = a.lon_deg * kRadPerDeg;
  const double sin_phi2 =
      std::sin(phi1) * std::cos(delta) + std::cos(phi1) * std::sin(delta) * std::cos(theta);
  const double phi2 = std::asin(std::clamp(sin_phi2, -1.0, 1.0));
  const double lambda2 = lambda1 + std::atan2(std::sin(theta) * std::sin(delta) * std::cos(phi1),
                                              std::cos(delta) - std::sin(phi1) * sin_phi2);
  double lon = std::remainder(lambda2 / kRadPerDeg, 360.0);  // normalise to [-180, 180]
  return {phi2 / kRadPerDeg, lon};
}

EarthModel parse_earth_model(std::string_view name) {
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (s == "sphere" || s == "fai-sphere" || s == "fai_sphere" || s == "fai") {
    return EarthModel::kFaiSphere;
  }
  if (s == "wgs84" || s == "wgs-84" || s == "ellipsoid") return EarthModel::kWgs84;
  throw core::InputError("", "unknown earth model \"" + std::string(name) +
                                 "\" (expected \"sphere\", \"fai-sphere\" or \"wgs84\")");
}

std::string earth_model_name(EarthModel model) { return model::json_name(model); }

}  // namespace optiline::geo
