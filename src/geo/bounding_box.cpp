#include "geo/bounding_box.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace optiline::geo {
namespace {

/** Calls f(lat) with every latitude on the meridian edge at `lon_deg` where the sphere distance
 *  from `p` can be extreme: the edge ends and the clamped stationary points. Along a meridian,
 *  cos d = A sin(lat) + B cos(lat) is a sinusoid, so its extremes on an interval lie there. */
template <class F>
void meridian_candidates(LatLon p, double lon_deg, double lat_min, double lat_max, F&& f) {
  const double a = std::sin(p.lat_deg * kRadPerDeg);
  const double b = std::cos(p.lat_deg * kRadPerDeg) * std::cos((lon_deg - p.lon_deg) * kRadPerDeg);
  const double phi_star = std::atan2(a, b) / kRadPerDeg;  // where cos d peaks
  f(lat_min);
  f(lat_max);
  for (double s : {phi_star, phi_star + 180.0, phi_star - 180.0})
    f(std::clamp(s, lat_min, lat_max));
}

}  // namespace

void BoundingBox::extend(LatLon p) noexcept {
  lat_min_deg = std::min(lat_min_deg, p.lat_deg);
  lat_max_deg = std::max(lat_max_deg, p.lat_deg);
  lon_min_deg = std::min(lon_min_deg, p.lon_deg);
  lon_max_deg = std::max(lon_max_deg, p.lon_deg);
}

void BoundingBox::extend(const BoundingBox& other) noexcept {
  if (other.empty()) return;
  extend(LatLon{other.lat_min_deg, other.lon_min_deg});
  extend(LatLon{other.lat_max_deg, other.lon_max_deg});
}

bool BoundingBox::contains(LatLon p) const noexcept {
  return p.lat_deg >= lat_min_deg && p.lat_deg <= lat_max_deg && p.lon_deg >= lon_min_deg &&
         p.lon_deg <= lon_max_deg;
}

bool BoundingBox::intersects(const BoundingBox& o) const noexcept {
  return !empty() && !o.empty() && lat_min_deg <= o.lat_max_deg && o.lat_min_deg <= lat_max_deg &&
         lon_min_deg <= o.lon_max_deg && o.lon_min_deg <= lon_max_deg;
}

LatLon BoundingBox::centre() const noexcept {
  return {(lat_min_deg + lat_max_deg) / 2, (lon_min_deg + lon_max_deg) / 2};
}

BoundingBox BoundingBox::expanded_km(double margin_km) const noexcept {
  if (empty()) return *this;
  BoundingBox b = *this;
  const double dlat = margin_km / kFaiEarthRadiusKm / kRadPerDeg;
  b.lat_min_deg = std::max(-90.0, lat_min_deg - dlat);
  b.lat_max_deg = std::min(90.0, lat_max_deg + dlat);
  // The widest parallel of the box needs the largest longitude margin.
  const double max_abs_lat =
      std::min(89.0, std::max(std::abs(b.lat_min_deg), std::abs(b.lat_max_deg)));
  const double dlon = dlat / std::cos(max_abs_lat * kRadPerDeg);
  b.lon_min_deg = lon_min_deg - dlon;
  b.lon_max_deg = lon_max_deg + dlon;
  return b;
}

LatLon BoundingBox::clamp(LatLon p) const noexcept {
  return {std::clamp(p.lat_deg, lat_min_deg, lat_max_deg),
          std::clamp(p.lon_deg, lon_min_deg, lon_max_deg)};
}

double BoundingBox::min_sphere_distance_km(LatLon p) const noexcept {
  if (empty()) return 0;
  if (contains(p)) return 0;
  // Along a parallel, distance grows with |dlon|, so the parallel edges are nearest at the
  // clamped longitude; the meridian edges are handled by their stationary points.
  double best = std::min(
      sphere_distance_km(p, {lat_min_deg, std::clamp(p.lon_deg, lon_min_deg, lon_max_deg)}),
      sphere_distance_km(p, {lat_max_deg, std::clamp(p.lon_deg, lon_min_deg, lon_max_deg)}));
  for (double lon : {lon_min_deg, lon_max_deg}) {
    meridian_candidates(p, lon, lat_min_deg, lat_max_deg, [&](double lat) {
      best = std::min(best, sphere_distance_km(p, {lat, lon}));
    });
  }
  return best;
}

double BoundingBox::max_sphere_distance_km(LatLon p) const noexcept {
  if (empty()) return 0;
  // The only interior maximum of the distance is the antipode of p.
  const LatLon anti{-p.lat_deg, std::remainder(p.lon_deg + 180.0, 360.0)};
  if (contains(anti) || contains({anti.lat_deg, anti.lon_deg + 360.0}) ||
      contains({anti.lat_deg, anti.lon_deg - 360.0})) {
    return std::numbers::pi * kFaiEarthRadiusKm;
  }
  double best = 0;
  for (double lon : {lon_min_deg, lon_max_deg}) {
    meridian_candidates(p, lon, lat_min_deg, lat_max_deg, [&](double lat) {
      best = std::max(best, sphere_distance_km(p, {lat, lon}));
    });
  }
  // Along a parallel the farthest point is an end (largest |dlon|), already a corner above,
  // unless |dlon| passes 180 inside the edge.
  for (double lat : {lat_min_deg, lat_max_deg}) {
    for (double k : {-1.0, 1.0}) {
      const double lon = p.lon_deg + k * 180.0;
      if (lon >= lon_min_deg && lon <= lon_max_deg)
        best = std::max(best, sphere_distance_km(p, {lat, lon}));
    }
  }
  return best;
}

}  // namespace optiline::geo
