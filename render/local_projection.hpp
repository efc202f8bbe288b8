#pragma once
/** The renderer's own map projection (render/ may not use geo/): azimuthal equidistant on the
 *  FAI sphere (R = 6371 km), centred on the flight. Distances and bearings from the centre are
 *  exact; over a 200 km flight the scale elsewhere is off by < 0.01%, so plates can carry a true
 *  scale bar. North is up along the central meridian. */
#include <string>
#include <vector>

namespace optiline::render {

/** A local projection to kilometres east (x) and north (y) of a centre. */
class LocalProjection {
 public:
  /** Centred on (lat0_deg, lon0_deg). */
  LocalProjection(double lat0_deg, double lon0_deg);
  /** Centred on the middle of the bounding box of the points. */
  static LocalProjection centred_on(const std::vector<double>& lat_deg,
                                    const std::vector<double>& lon_deg);
  /** Projects (lat, lon) degrees to km east and north of the centre. */
  void forward(double lat_deg, double lon_deg, double& x_km, double& y_km) const;
  /** Human-readable name with the centre, for the plate. */
  std::string name() const;
  /** Centre latitude, degrees. */
  double lat0_deg() const { return lat0_; }
  /** Centre longitude, degrees. */
  double lon0_deg() const { return lon0_; }

 private:
  double lat0_, lon0_;
  double sin0_, cos0_;
};

}  // namespace optiline::render
