#pragma once
/** Distances on the earth: the FAI sphere (haversine, R = 6371.0 km, FAI Sporting Code S7
 *  section 2) and the WGS84 ellipsoid (Karney's geodesic inverse via GeographicLib, exact to
 *  nanometres and convergent for near-antipodal points, unlike Vincenty). */
#include <string>
#include <string_view>

#include "model/earth_model.hpp"

namespace optiline::geo {

/** FAI sphere radius, km (FAI Sporting Code Section 7, Common Section, "FAI Sphere"). */
inline constexpr double kFaiEarthRadiusKm = 6371.0;
/** Radians per degree. */
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/** Which earth model a rule set measures on (the result's enum, model/earth_model.hpp). */
using EarthModel = model::EarthModel;

/** A WGS84 position in degrees (south and west negative). */
struct LatLon {
  double lat_deg = 0;  ///< latitude, degrees
  double lon_deg = 0;  ///< longitude, degrees
};

/** Great-circle distance on the FAI sphere (haversine), km. */
double sphere_distance_km(LatLon a, LatLon b) noexcept;

/** The sine and cosine of a latitude, for the overloads below that take them (a track's
 *  consecutive steps share a fix, so each fix's are computed once, not twice). */
struct LatTrig {
  double sin_lat = 0, cos_lat = 1;
};
/** sin and cos of `lat_deg` (radians from degrees by kRadPerDeg, as the functions above). */
LatTrig lat_trig(double lat_deg) noexcept;

/** sphere_distance_km(a, b) with the cosines of a's and b's latitudes given: the same double. */
double sphere_distance_km(LatLon a, LatLon b, double cos_lat_a, double cos_lat_b) noexcept;

/** Geodesic distance on the WGS84 ellipsoid (Karney 2013), km. */
double wgs84_distance_km(LatLon a, LatLon b);

/** Distance between two points under `model`, km. */
double distance_km(EarthModel model, LatLon a, LatLon b);

/** Initial bearing from a to b on the FAI sphere, degrees clockwise from north in [0, 360). */
double sphere_bearing_deg(LatLon a, LatLon b) noexcept;

/** sphere_bearing_deg(a, b) with the sines and cosines of the latitudes given: the same double. */
double sphere_bearing_deg(LatLon a, LatLon b, const LatTrig& ta, const LatTrig& tb) noexcept;

/** The point at `distance_km` along bearing `bearing_deg` from `a` on the FAI sphere. */
LatLon sphere_destination(LatLon a, double bearing_deg, double distance_km) noexcept;

/** Parses "sphere" / "fai-sphere" / "fai_sphere" / "wgs84" (case-insensitive); throws
 *  core::InputError naming the accepted values otherwise. */
EarthModel parse_earth_model(std::string_view name);

/** The canonical name of a model, its JSON name: "sphere" or "wgs84". */
std::string earth_model_name(EarthModel model);

}  // namespace optiline::geo
