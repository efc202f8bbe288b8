/** The one local projection: its accuracy claim (local_projection.hpp) against independent
 *  oracles: the haversine on the FAI sphere, GeographicLib's geodesic on WGS84. */
#include "core/local_projection.hpp"

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <random>

using optiline::core::LocalProjection;
using optiline::core::ProjectionEarth;

namespace {

constexpr double kDeg = M_PI / 180;

/** Great-circle distance on the R = 6371 km sphere (haversine), km. */
double haversine_km(double la1, double lo1, double la2, double lo2) {
  const double h =
      std::pow(std::sin((la2 - la1) * kDeg / 2), 2) +
      std::cos(la1 * kDeg) * std::cos(la2 * kDeg) * std::pow(std::sin((lo2 - lo1) * kDeg / 2), 2);
  return 2 * 6371.0 * std::asin(std::sqrt(h));
}

double wgs84_km(double la1, double lo1, double la2, double lo2) {
  double s12 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(la1, lo1, la2, lo2, s12);
  return s12 / 1000;
}

}  // namespace

TEST(LocalProjection, DistancesAndBearingsFromTheCentreAreExact) {
  const LocalProjection p(45.9, 6.9);
  double x = 1, y = 1;
  p.forward(45.9, 6.9, x, y);
  EXPECT_NEAR(x, 0, 1e-12);
  EXPECT_NEAR(y, 0, 1e-12);
  // One degree due north on the FAI sphere: 6371 pi / 180 km, straight up.
  p.forward(46.9, 6.9, x, y);
  EXPECT_NEAR(x, 0, 1e-9);
  EXPECT_NEAR(y, 6371.0 * kDeg, 1e-9);
  for (const auto& [la, lo] : {std::pair{46.4, 6.9}, {45.9, 8.1}, {44.0, 5.0}, {-10.0, 100.0}}) {
    p.forward(la, lo, x, y);
    EXPECT_NEAR(std::hypot(x, y), haversine_km(45.9, 6.9, la, lo), 1e-8) << la << " " << lo;
    double la2 = 0, lo2 = 0;
    p.inverse(x, y, la2, lo2);
    EXPECT_NEAR(la2, la, 1e-9);
    EXPECT_NEAR(lo2, lo, 1e-9);
  }
  // East of the centre along the parallel: x > 0, and the parallel curves north of the
  // great circle that starts due east.
  p.forward(45.9, 7.9, x, y);
  EXPECT_GT(x, 0);
  EXPECT_GT(y, 0);
}

TEST(LocalProjection, Wgs84DistancesFromTheCentreAreGeodesics) {
  const LocalProjection p(47.2, 11.4, ProjectionEarth::kWgs84);
  for (const auto& [la, lo] : {std::pair{47.25, 11.4}, {47.2, 11.5}, {46.0, 9.0}}) {
    double x = 0, y = 0;
    p.forward(la, lo, x, y);
    EXPECT_NEAR(std::hypot(x, y), wgs84_km(47.2, 11.4, la, lo), 1e-9);
  }
  // And it is not the sphere: one degree north differs by far more than the tolerance.
  double x = 0, y = 0;
  p.forward(48.2, 11.4, x, y);
  EXPECT_GT(std::fabs(y - 6371.0 * kDeg), 0.005);  // 10 m at 48 deg
}

TEST(LocalProjection, PlaneDistancesWithin150KmAreTrueToAHundredthOfAPercent) {
  // The claim in local_projection.hpp, over random pairs within 150 km of random centres.
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> lat(-70, 70), lon(-180, 180), bearing(0, 360),
      radius(0, 150);
  double worst = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double la0 = lat(rng), lo0 = lon(rng);
    const LocalProjection p(la0, lo0);
    double xa = 0, ya = 0, xb = 0, yb = 0, la_a = 0, lo_a = 0, la_b = 0, lo_b = 0;
    const double ra = radius(rng), ba = bearing(rng) * kDeg, rb = radius(rng),
                 bb = bearing(rng) * kDeg;
    p.inverse(ra * std::sin(ba), ra * std::cos(ba), la_a, lo_a);
    p.inverse(rb * std::sin(bb), rb * std::cos(bb), la_b, lo_b);
    p.forward(la_a, lo_a, xa, ya);
    p.forward(la_b, lo_b, xb, yb);
    const double truth = haversine_km(la_a, lo_a, la_b, lo_b);
    if (truth < 1) continue;
    worst = std::max(worst, std::fabs(std::hypot(xa - xb, ya - yb) / truth - 1));
  }
  EXPECT_LT(worst, 1e-4);  // the scale c / sin c at 150 km is 1 + 9.2e-5
  EXPECT_GT(worst, 1e-5);  // the projection does distort: the check is not vacuous
}

TEST(LocalProjection, CentredOnTheBoundingBoxMiddle) {
  const auto p = LocalProjection::centred_on({45.0, 46.0, 45.5}, {7.0, 8.0, 9.0});
  EXPECT_DOUBLE_EQ(p.lat0_deg(), 45.5);
  EXPECT_DOUBLE_EQ(p.lon0_deg(), 8.0);
  // Across the antimeridian the middle is at 180, not at 0.
  const auto across = LocalProjection::centred_on({10.0, 10.0}, {179.9, -179.9});
  EXPECT_NEAR(std::fabs(across.lon0_deg()), 180, 1e-9);
  const auto none = LocalProjection::centred_on({}, {});
  EXPECT_DOUBLE_EQ(none.lat0_deg(), 0);
}
