#pragma once
/** The one local flat projection, for engines and renderer alike (the simulator's flights, the
 *  plates' maps and 3-D views, a course's geographic frame): azimuthal equidistant about a
 *  centre (GeographicLib::AzimuthalEquidistant, Snyder 1987 section 25) on the FAI sphere or
 *  the WGS84 ellipsoid, x east and y north of the centre, km.
 *  Accuracy (tests/core/local_projection_test.cpp): distances and bearings from the centre are
 *  exact geodesics; between two points within 150 km of the centre the plane distance is within
 *  0.01% of the great-circle one (the scale c / sin c reaches 1 + 9.2e-5 at 150 km), so a
 *  plate's scale bar is true to that. */
#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <vector>

namespace optiline::core {

/** Radius of the FAI sphere (FAI Sporting Code section 7 general, "FAI sphere"), km. */
inline constexpr double kFaiSphereRadiusKm = 6371.0;

/** The earth a projection is computed on. */
enum class ProjectionEarth {
  kFaiSphere,  ///< sphere of radius kFaiSphereRadiusKm (XC scoring, plates)
  kWgs84,      ///< WGS84 ellipsoid (GNSS positions in metres, e.g. a course on a real slope)
};

/** Azimuthal equidistant projection about a centre, km. */
class LocalProjection {
 public:
  /** Centred on (lat0_deg, lon0_deg), degrees. */
  LocalProjection(double lat0_deg, double lon0_deg,
                  ProjectionEarth earth = ProjectionEarth::kFaiSphere);
  /** Centred on the middle of the points' lat/lon bounding box, longitudes taken the short way
   *  round (a track across the antimeridian is centred on it); (0, 0) when there are none. */
  static LocalProjection centred_on(const std::vector<double>& lat_deg,
                                    const std::vector<double>& lon_deg,
                                    ProjectionEarth earth = ProjectionEarth::kFaiSphere);
  /** Projects (lat, lon) degrees to km east (x) and north (y) of the centre. */
  void forward(double lat_deg, double lon_deg, double& x_km, double& y_km) const;
  /** Maps a plane point (km east, north) back to (lat, lon) degrees. */
  void inverse(double x_km, double y_km, double& lat_deg, double& lon_deg) const;
  /** Centre latitude, degrees. */
  double lat0_deg() const noexcept { return lat0_; }
  /** Centre longitude, degrees. */
  double lon0_deg() const noexcept { return lon0_; }
  /** The earth it projects on. */
  ProjectionEarth earth() const noexcept { return earth_; }

 private:
  double lat0_, lon0_;
  ProjectionEarth earth_;
  GeographicLib::AzimuthalEquidistant proj_;
};

}  // namespace optiline::core
