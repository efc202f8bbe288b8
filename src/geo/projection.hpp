#pragma once
/** A local flat projection about a centre (azimuthal equidistant on the FAI sphere), for plates
 *  and the simulator: distances and bearings from the centre are exact on the sphere, and the
 *  distortion elsewhere stays below 0.1% within 150 km of the centre. */
#include "geo/earth.hpp"

namespace optiline::geo {

/** A point in the local plane: x east, y north, km. */
struct PlaneXY {
  double x_km = 0;  ///< east of the centre, km
  double y_km = 0;  ///< north of the centre, km
};

/** Azimuthal equidistant projection on the FAI sphere about `centre`. */
class LocalProjection {
 public:
  /** A projection centred on `centre`. */
  explicit LocalProjection(LatLon centre) noexcept;
  /** The projection centre. */
  LatLon centre() const noexcept { return centre_; }
  /** Projects a position to the plane, km. */
  PlaneXY forward(LatLon p) const noexcept;
  /** Maps a plane point back to a position. */
  LatLon inverse(PlaneXY q) const noexcept;

 private:
  LatLon centre_;
  double sin_lat0_, cos_lat0_;
};

}  // namespace optiline::geo
