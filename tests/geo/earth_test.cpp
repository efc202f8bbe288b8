/** Distances against published reference values: GeographicLib's own test set (C. F. F. Karney,
 *  tests/geodtest.cpp, "testcases", WGS84 s12 in metres), the near-antipodal pair from the
 *  Wikipedia "Vincenty's formulae" article where Vincenty's iteration fails (Karney's values),
 *  and the FAI sphere against closed forms and the spherical law of cosines. */
#include "geo/earth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "model/xc_score.hpp"

using optiline::geo::distance_km;
using optiline::geo::EarthModel;
using optiline::geo::LatLon;

namespace {

struct Case {
  double lat1, lon1, lat2, lon2, s12_m;
};

// GeographicLib tests/geodtest.cpp testcases (lat1, lon1, lat2, lon2, s12).
constexpr Case kKarney[] = {
    {35.60777, -139.44815, -11.17491, -69.95921, 8935244.5604818305},
    {55.52454, 106.05087, 77.03196, 197.18234, 4105086.1713924406},
    {-21.97856, 142.59065, 41.84138, 98.56635, 8394328.894657671},
    {-50.56724, -16.30485, -33.56571, -94.97412, 6455670.5118668696},
    {-87.85331, 85.66836, 66.48646, 16.09921, 17286615.3147144645},
    {-41.22777, 122.32875, -7.57291, 130.37946, 3812686.035106021},
};

double law_of_cosines_km(LatLon a, LatLon b) {
  constexpr double r = std::numbers::pi / 180;
  const double c =
      std::sin(a.lat_deg * r) * std::sin(b.lat_deg * r) +
      std::cos(a.lat_deg * r) * std::cos(b.lat_deg * r) * std::cos((b.lon_deg - a.lon_deg) * r);
  return optiline::geo::kFaiEarthRadiusKm * std::acos(c);
}

}  // namespace

TEST(Wgs84, KarneyTestCases) {
  for (const Case& c : kKarney) {
    SCOPED_TRACE(c.s12_m);
    // GeographicLib is accurate to 15 nm; allow 1 mm for the km round trip.
    EXPECT_NEAR(distance_km(EarthModel::kWgs84, {c.lat1, c.lon1}, {c.lat2, c.lon2}) * 1000, c.s12_m,
                1e-3);
    EXPECT_NEAR(distance_km(EarthModel::kWgs84, {c.lat2, c.lon2}, {c.lat1, c.lon1}) * 1000, c.s12_m,
                1e-3);
  }
}

TEST(Wgs84, NearAntipodalWhereVincentyFails) {
  // Wikipedia, "Vincenty's formulae", Nearly antipodal points: Vincenty converges slowly for the
  // first and not at all for the second; the geodesic lengths are Karney's.
  EXPECT_NEAR(optiline::geo::wgs84_distance_km({0, 0}, {0.5, 179.5}) * 1000, 19936288.579, 1e-3);
  EXPECT_NEAR(optiline::geo::wgs84_distance_km({0, 0}, {0.5, 179.7}) * 1000, 19944127.421, 1e-3);
  // Exactly antipodal on the equator: the shortest path runs over a pole, half a meridian
  // (the WGS84 quarter meridian is 10 001 965.729 m).
  EXPECT_NEAR(optiline::geo::wgs84_distance_km({0, 0}, {0, 180}) * 1000, 2 * 10001965.7293, 1e-3);
}

TEST(Wgs84, ZeroAndTinyDistances) {
  EXPECT_EQ(optiline::geo::wgs84_distance_km({46.5, 7.25}, {46.5, 7.25}), 0.0);
  // GeographicLib geodtest GeodSolve4 (short-line bug): 0.072 m.
  EXPECT_NEAR(
      optiline::geo::wgs84_distance_km({36.493349428792, 0}, {36.49334942879201, .0000008}) * 1000,
      0.072, 0.5e-3);
}

TEST(FaiSphere, ClosedForms) {
  const double r = optiline::geo::kFaiEarthRadiusKm;
  EXPECT_EQ(r, 6371.0);
  // One degree of the equator: 2 pi R / 360 = 111.19492664455873 km.
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {0, 0}, {0, 1}), 111.19492664455873, 1e-9);
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {0, 0}, {1, 0}), 111.19492664455873, 1e-9);
  // Equator to pole: pi R / 2.
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {0, 17}, {90, 0}), 10007.543398010286, 1e-9);
  // Antipodes: pi R to full precision (asin(sqrt h) would be 0.2 m short here) and no NaN.
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {10, 20}, {-10, -160}), 20015.086796020572, 1e-9);
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {0.5, 0}, {-0.5, 180}), 20015.086796020572, 1e-9);
  // Near-antipodal: pi R less the distance to the antipode, (0.5 S, 180 E) to (0.5 S, 179.9 E).
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {0.5, 0}, {-0.5, 179.9}),
              20015.086796020572 - distance_km(EarthModel::kFaiSphere, {-0.5, 180}, {-0.5, 179.9}),
              1e-9);
  EXPECT_EQ(distance_km(EarthModel::kFaiSphere, {46, 8}, {46, 8}), 0.0);
}

TEST(FaiSphere, HandComputedAgainstLawOfCosines) {
  // 45N, 0E to 45N, 1E: cos c = sin^2 45 + cos^2 45 cos 1 deg -> 78.62618767687 km.
  EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, {45, 0}, {45, 1}), 78.62618767687454, 1e-8);
  const LatLon pairs[][2] = {
      {{46.5, 6.5}, {46.0, 7.5}}, {{-33.9, 18.4}, {51.5, -0.1}}, {{64.1, -21.9}, {-54.8, -68.3}}};
  for (const auto& p : pairs) {
    EXPECT_NEAR(distance_km(EarthModel::kFaiSphere, p[0], p[1]), law_of_cosines_km(p[0], p[1]),
                1e-6);
  }
}

TEST(FaiSphere, SphereAndEllipsoidDifferAsExpected) {
  // North-south in the Alps the ellipsoid's meridian degree (111.13 km at 46N) is shorter than the
  // sphere's 111.19 km; east-west it is longer (the prime vertical radius exceeds 6371 km).
  const LatLon a{46, 8}, north{47, 8}, east{46, 9};
  EXPECT_LT(distance_km(EarthModel::kWgs84, a, north),
            distance_km(EarthModel::kFaiSphere, a, north));
  EXPECT_GT(distance_km(EarthModel::kWgs84, a, east), distance_km(EarthModel::kFaiSphere, a, east));
}

TEST(FaiSphere, BearingAndDestinationRoundTrip) {
  const LatLon a{46.3, 7.1};
  for (double brg : {0.0, 37.5, 90.0, 181.0, 300.0}) {
    const LatLon b = optiline::geo::sphere_destination(a, brg, 87.6);
    EXPECT_NEAR(optiline::geo::sphere_distance_km(a, b), 87.6, 1e-9);
    EXPECT_NEAR(optiline::geo::sphere_bearing_deg(a, b), brg, 1e-9);
  }
  EXPECT_NEAR(optiline::geo::sphere_bearing_deg({0, 0}, {0, 1}), 90.0, 1e-12);
  EXPECT_NEAR(optiline::geo::sphere_bearing_deg({0, 0}, {-1, 0}), 180.0, 1e-12);
}

TEST(EarthModelName, ParsesAndRefuses) {
  EXPECT_EQ(optiline::geo::parse_earth_model("sphere"), EarthModel::kFaiSphere);
  EXPECT_EQ(optiline::geo::parse_earth_model("FAI-Sphere"), EarthModel::kFaiSphere);
  EXPECT_EQ(optiline::geo::parse_earth_model("wgs84"), EarthModel::kWgs84);
  EXPECT_EQ(optiline::geo::earth_model_name(EarthModel::kWgs84), "wgs84");
  EXPECT_EQ(optiline::geo::earth_model_name(EarthModel::kFaiSphere), "sphere");
  EXPECT_THROW(optiline::geo::parse_earth_model("flat"), optiline::core::InputError);
}

TEST(EarthModelName, TheScoreRecordsItAsTheEnumAndRefusesAnUnknownName) {
  // The rule set's earth model is the engine's enum in the score, written under the same names
  // the rule files use, and read strictly: a score file naming another model is refused.
  nlohmann::json j = {{"name", "r"}, {"earth_model", "wgs84"}};
  const auto rules = j.get<optiline::model::XcRulesInfo>();
  EXPECT_EQ(rules.earth_model, EarthModel::kWgs84);
  EXPECT_EQ(nlohmann::json(rules)["earth_model"], "wgs84");
  EXPECT_EQ(nlohmann::json(optiline::model::XcRulesInfo{})["earth_model"], "sphere");
  j["earth_model"] = "flat";
  EXPECT_THROW(j.get<optiline::model::XcRulesInfo>(), nlohmann::json::exception);
}
