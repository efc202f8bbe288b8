#pragma once
/** A latitude/longitude rectangle (for plates, the bounding-rectangle tree and clipping). Boxes
 *  do not wrap the antimeridian: a track crossing it spans the long way round. */
#include <limits>

#include "geo/earth.hpp"

namespace optiline::geo {

/** Axis-aligned lat/lon box in degrees; empty until a point is added. */
struct BoundingBox {
  double lat_min_deg = std::numeric_limits<double>::infinity();   ///< degrees
  double lat_max_deg = -std::numeric_limits<double>::infinity();  ///< degrees
  double lon_min_deg = std::numeric_limits<double>::infinity();   ///< degrees
  double lon_max_deg = -std::numeric_limits<double>::infinity();  ///< degrees

  /** True when no point has been added. */
  bool empty() const noexcept { return lat_min_deg > lat_max_deg; }
  /** Grows the box to hold `p`. */
  void extend(LatLon p) noexcept;
  /** Grows the box to hold `other`. */
  void extend(const BoundingBox& other) noexcept;
  /** True when `p` lies inside or on the edge. */
  bool contains(LatLon p) const noexcept;
  /** True when the boxes share at least one point. */
  bool intersects(const BoundingBox& other) const noexcept;
  /** The centre of the box (midpoints of the ranges). */
  LatLon centre() const noexcept;
  /** The box grown by `margin_km` on every side (on the FAI sphere). */
  BoundingBox expanded_km(double margin_km) const noexcept;
  /** The point of the box nearest to `p` (clamped lat/lon). */
  LatLon clamp(LatLon p) const noexcept;
  /** Lower bound on the sphere distance from `p` to any point of the box, km. */
  double min_sphere_distance_km(LatLon p) const noexcept;
  /** Upper bound on the sphere distance from `p` to any point of the box, km. */
  double max_sphere_distance_km(LatLon p) const noexcept;
};

}  // namespace optiline::geo
