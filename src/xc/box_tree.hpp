#pragma once
/** The geometry the solver searches over: the track's fixes as 3-D points (km) on the FAI sphere
 *  or the WGS84 ellipsoid, exact distances per the rule set's earth model, admissible distance
 *  bounds from chords, and a bounding-box tree over fix index ranges (Palkovsky 2010: the
 *  branch-and-bound bounds each turnpoint range by the box of its fixes). */
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geo/earth.hpp"

namespace optiline::xc {

/** A 3-D point, km (earth-centred). */
struct Vec3 {
  double x = 0, y = 0, z = 0;
};

/** An axis-aligned 3-D box, km. */
struct Box3 {
  double lo[3] = {0, 0, 0};
  double hi[3] = {0, 0, 0};
};

// The chord functions are inline: the node bounds call them dozens of times per node.

/** Largest chord between any point of `a` and any point of `b`, km (exact for 1-point boxes). */
inline double max_chord_km(const Box3& a, const Box3& b) noexcept {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max(a.hi[k] - b.lo[k], b.hi[k] - a.lo[k]);
    s += d * d;
  }
  return std::sqrt(s);
}
/** Smallest chord between the boxes (0 when they overlap), km: a true lower bound. */
inline double min_chord_km(const Box3& a, const Box3& b) noexcept {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]});
    s += d * d;
  }
  return std::sqrt(s);
}
/** Chord between two points, km. */
inline double chord_km(const Vec3& a, const Vec3& b) noexcept {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/** The fixes of one flight under one earth model: exact distances and chord bounds. */
class TrackGeometry {
 public:
  /** Builds the 3-D points of `track` (degrees) for `model`. */
  TrackGeometry(std::vector<geo::LatLon> track, geo::EarthModel model);

  /** Number of fixes. */
  std::int64_t size() const noexcept { return static_cast<std::int64_t>(latlon_.size()); }
  /** Fix `i` in degrees. */
  const geo::LatLon& latlon(std::int64_t i) const noexcept { return latlon_[i]; }
  /** Fix `i` as a 3-D point, km. */
  const Vec3& point(std::int64_t i) const noexcept { return xyz_[i]; }
  /** The earth model. */
  geo::EarthModel model() const noexcept { return model_; }

  /** Exact distance under the earth model (haversine or Karney geodesic), km. */
  double distance_km(std::int64_t i, std::int64_t j) const;
  /** Exact distance between two positions, km. */
  double distance_km(geo::LatLon a, geo::LatLon b) const;

  /** An upper bound on the surface distance of two points `chord` km apart (or less), km.
   *  On the ellipsoid the normal section through two points is a plane curve whose curvature
   *  never exceeds 1/M_min (M_min = a(1-e^2), the meridian radius at the equator); by Schur's
   *  comparison its length, and so the geodesic's, is at most the arc of that radius over the
   *  same chord; the relative margin covers Meusnier's tilt (< 1e-6 for flight-sized arcs).
   *  2R asin(c / 2R) = c + c^3 / (24 R^2) + 3 c^5 / (640 R^4) + ... (all terms positive): below
   *  c = R / 4 the remainder after the 5th-order term is under 1e-3 of it, hence the 1.001. */
  double upper_from_chord(double chord) const noexcept {
    double arc;
    if (chord < radius_km_ / 4) {
      const double q = chord * chord * inv_r2_;
      arc = chord * (1 + q * (1.0 / 24) + q * q * (3.0 / 640 * 1.001));
    } else {
      arc = 2 * radius_km_ * std::asin(std::min(1.0, chord / (2 * radius_km_)));
    }
    return arc * (1 + upper_rel_) + 1e-9;
  }
  /** upper_from_chord's radius (the sphere's R, or WGS84's smallest M), km. */
  double bound_radius_km() const noexcept { return radius_km_; }
  /** upper_from_chord's 1 / radius^2, 1/km^2. */
  double bound_inv_r2() const noexcept { return inv_r2_; }
  /** upper_from_chord's relative margin. */
  double bound_upper_rel() const noexcept { return upper_rel_; }
  /** A lower bound on the surface distance of two points `chord` km apart (or more), km: the
   *  chord itself on the ellipsoid, a truncated arc series on the sphere. */
  double lower_from_chord(double chord) const noexcept {
    if (!sphere_) return std::max(0.0, chord * (1 - 1e-12) - 1e-9);
    double arc;
    if (chord < radius_km_ / 4) {
      arc = chord * (1 + chord * chord * inv_r2_ * (1.0 / 24));
    } else {
      arc = 2 * radius_km_ * std::asin(std::min(1.0, chord / (2 * radius_km_)));
    }
    return std::max(0.0, arc * (1 - 1e-11) - 1e-9);
  }

 private:
  std::vector<geo::LatLon> latlon_;
  std::vector<Vec3> xyz_;
  geo::EarthModel model_;
  double radius_km_;  // radius for the chord-to-arc bound (sphere R, or the smallest WGS84 M)
  double inv_r2_;
  double upper_rel_;
  bool sphere_;
};

/** The fixes under one node of the power-of-two partition (inclusive; last < first: none). */
struct FixRange {
  std::int64_t first = 0, last = -1;
};

/** Leaves of the partition of n fixes: the smallest power of two >= n (1 for n <= 1). */
std::int64_t partition_leaves(std::int64_t n) noexcept;

/** The one power-of-two partition of fix indices [0, n) with `leaves` = partition_leaves(n):
 *  node `k` in heap order (1 = all fixes, children 2k and 2k+1) at level L = floor(log2 k) holds
 *  the leaves/2^L fixes from (k - 2^L) leaves/2^L on, cut at n (a node past the last fix has
 *  last = first - 1). Used by BoxTree and the score's
 *  tree levels (the search plate). */
FixRange partition_node(std::int64_t n, std::int64_t leaves, std::int64_t k) noexcept;

/** A complete binary tree over fix indices [0, n) in heap order (node 1 = all fixes, children
 *  2k and 2k+1), each node holding the 3-D box of its fixes. */
class BoxTree {
 public:
  /** Builds the tree over `geometry`'s points. */
  explicit BoxTree(const TrackGeometry& geometry);

  /** Number of leaves (a power of two >= the number of fixes). */
  std::int64_t leaves() const noexcept { return leaves_; }
  /** First fix index of node `k`. */
  std::int64_t first(std::int64_t k) const noexcept { return node_[k].first; }
  /** Last fix index of node `k` (inclusive; < first when the node holds no fix). */
  std::int64_t last(std::int64_t k) const noexcept { return node_[k].last; }
  /** Number of fixes under node `k`. */
  std::int64_t count(std::int64_t k) const noexcept {
    const Node& n = node_[k];
    return n.last >= n.first ? std::int64_t{n.last} - n.first + 1 : 0;
  }
  /** The box of node `k`. */
  const Box3& box(std::int64_t k) const noexcept { return node_[k].box; }
  /** Squared diagonal of node `k`'s box, km^2 (how much a split can still tighten). */
  double diagonal2(std::int64_t k) const noexcept { return node_[k].diag2; }
  /** Total number of node slots (2 * leaves). */
  std::int64_t slots() const noexcept { return 2 * leaves_; }

 private:
  // Everything the searches read of a node in one 64-byte record (one cache line), so a
  // visit costs one memory access, not four; fix indices fit 32 bits (kMaxIgcFixes is 500 000).
  struct alignas(64) Node {
    Box3 box;
    double diag2 = 0;
    std::int32_t first = 0, last = -1;
  };
  std::int64_t leaves_ = 1;
  std::vector<Node> node_;
};

}  // namespace optiline::xc
