// Track geometry and the bounding-box tree of the XC solver (Palkovsky 2010, section 3: bounding
// rectangles of index ranges). Bounds are in 3-D chords rather than lat/lon rectangles: a chord
// between two boxes is bounded exactly per axis, so a minimum-distance bound is a true lower
// bound even when the boxes overlap or are closest along an edge (the flaw of vertex-only
// bounds).
#include "xc/box_tree.hpp"

#include <GeographicLib/Constants.hpp>
#include <algorithm>
#include <bit>
#include <cmath>

namespace optiline::xc {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
// WGS84 (GeographicLib constants), km.
const double kWgs84A = GeographicLib::Constants::WGS84_a() / 1000.0;
const double kWgs84F = GeographicLib::Constants::WGS84_f();
const double kWgs84E2 = kWgs84F * (2 - kWgs84F);

}  // namespace

TrackGeometry::TrackGeometry(std::vector<geo::LatLon> track, geo::EarthModel model)
    : latlon_(std::move(track)), model_(model) {
  xyz_.reserve(latlon_.size());
  for (const auto& p : latlon_) {
    const double phi = p.lat_deg * kDegToRad, lam = p.lon_deg * kDegToRad;
    const double cp = std::cos(phi), sp = std::sin(phi);
    if (model_ == geo::EarthModel::kFaiSphere) {
      const double r = geo::kFaiEarthRadiusKm;
      xyz_.push_back({r * cp * std::cos(lam), r * cp * std::sin(lam), r * sp});
    } else {
      const double n = kWgs84A / std::sqrt(1 - kWgs84E2 * sp * sp);
      xyz_.push_back({n * cp * std::cos(lam), n * cp * std::sin(lam), n * (1 - kWgs84E2) * sp});
    }
  }
  // On the ellipsoid the normal section through two points is a plane curve whose curvature
  // never exceeds 1/M_min (M_min = a(1-e^2), the meridian radius at the equator); by Schur's
  // comparison its length, and so the geodesic's, is at most the arc of that radius over the
  // same chord. The margin below covers Meusnier's tilt (< 1e-6 for flight-sized arcs).
  radius_km_ =
      model_ == geo::EarthModel::kFaiSphere ? geo::kFaiEarthRadiusKm : kWgs84A * (1 - kWgs84E2);
  inv_r2_ = 1 / (radius_km_ * radius_km_);
  sphere_ = model_ == geo::EarthModel::kFaiSphere;
  upper_rel_ = sphere_ ? 1e-11 : 2e-6;
}

double TrackGeometry::distance_km(std::int64_t i, std::int64_t j) const {
  return geo::distance_km(model_, latlon_[i], latlon_[j]);
}

double TrackGeometry::distance_km(geo::LatLon a, geo::LatLon b) const {
  return geo::distance_km(model_, a, b);
}

std::int64_t partition_leaves(std::int64_t n) noexcept {
  return static_cast<std::int64_t>(
      std::bit_ceil(static_cast<std::uint64_t>(std::max<std::int64_t>(n, 1))));
}

FixRange partition_node(std::int64_t n, std::int64_t leaves, std::int64_t k) noexcept {
  const int level = std::bit_width(static_cast<std::uint64_t>(k)) - 1;
  const std::int64_t width = leaves >> level;
  const std::int64_t first = (k - (std::int64_t{1} << level)) * width;
  // A node past the last fix holds none: last = first - 1, as its leaves' (count 0).
  return {first, first < n ? std::min(n - 1, first + width - 1) : first - 1};
}

BoxTree::BoxTree(const TrackGeometry& g) {
  const std::int64_t n = g.size();
  leaves_ = partition_leaves(n);
  node_.assign(static_cast<std::size_t>(2 * leaves_), Node{});
  for (std::int64_t k = 1; k < 2 * leaves_; ++k) {
    const FixRange fixes = partition_node(n, leaves_, k);
    node_[k].first = static_cast<std::int32_t>(fixes.first);
    node_[k].last = static_cast<std::int32_t>(fixes.last);
  }
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& p = g.point(i);
    node_[leaves_ + i].box = Box3{{p.x, p.y, p.z}, {p.x, p.y, p.z}};
  }
  for (std::int64_t k = leaves_ - 1; k >= 1; --k) {
    const std::int64_t l = 2 * k, r = 2 * k + 1;
    Node& o = node_[k];
    if (count(r) == 0) {
      o.box = node_[l].box;
    } else if (count(l) == 0) {
      o.box = node_[r].box;
    } else {
      for (int a = 0; a < 3; ++a) {
        o.box.lo[a] = std::min(node_[l].box.lo[a], node_[r].box.lo[a]);
        o.box.hi[a] = std::max(node_[l].box.hi[a], node_[r].box.hi[a]);
      }
    }
    double d2 = 0;
    for (int a = 0; a < 3; ++a) d2 += (o.box.hi[a] - o.box.lo[a]) * (o.box.hi[a] - o.box.lo[a]);
    o.diag2 = d2;
  }
}

}  // namespace optiline::xc
