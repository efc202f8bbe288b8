/** Take-off and landing detection on the fixtures of tests/xc_input (make_fixtures.py). */
#include "xc/flight_detect.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "xc/flight.hpp"

namespace fs = std::filesystem;
using optiline::xc::IgcFile;

namespace {

const fs::path kFixtureDir = fs::path(OPTILINE_SOURCE_DIR) / "tests" / "xc_input";

/** A fixture's fixes and the flights detected in them. */
struct Loaded {
  IgcFile file;
  optiline::xc::FlightDetection detected;
};

Loaded load_detected(const std::string& name) {
  IgcFile f = optiline::xc::read_igc(kFixtureDir / name);
  optiline::xc::FlightDetection d = optiline::xc::detect_flights(f);
  return {std::move(f), std::move(d)};
}

bool has_diag(const Loaded& f, const std::string& needle) {
  for (const auto& d : f.detected.diagnostics) {
    if (d.message.find(needle) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST(FlightDetect, OneGlideIsOneFlight) {
  const Loaded f = load_detected("g-record.igc");  // 40 s still, 300 s glide, 60 s still
  ASSERT_EQ(f.detected.flights.size(), 1u);
  EXPECT_EQ(f.detected.default_flight, 0u);
  // Take-off: the last still fix before the glide (the window sees the motion 10 s early).
  EXPECT_NEAR(static_cast<double>(f.detected.flights[0].first), 39, 12);
  EXPECT_NEAR(static_cast<double>(f.detected.flights[0].last), 340, 12);
  EXPECT_FALSE(f.detected.flights[0].ground_travel);
}

TEST(FlightDetect, TwoFlightsAndTheFartherIsTheDefault) {
  const Loaded f = load_detected("two-flights.igc");
  ASSERT_EQ(f.detected.flights.size(), 2u);
  EXPECT_EQ(f.detected.default_flight, 1u);
  EXPECT_LT(f.detected.flights[0].last, f.detected.flights[1].first);
  EXPECT_TRUE(has_diag(f, "2 flights detected; flight 2"));
}

TEST(FlightDetect, TopLandingSplitsTheFlight) {
  const Loaded f = load_detected("top-landing.igc");
  ASSERT_EQ(f.detected.flights.size(), 2u);
  const auto gap =
      f.file.fixes[f.detected.flights[1].first].t_s - f.file.fixes[f.detected.flights[0].last].t_s;
  EXPECT_GT(gap, 240);  // 300 s standing, less the window and the take-off run
  EXPECT_EQ(f.detected.default_flight, 1u);
}

TEST(FlightDetect, HikeIsNotFlight) {
  const Loaded f = load_detected("hike-and-fly.igc");
  ASSERT_EQ(f.detected.flights.size(), 1u);
  // 900 s of hiking, 40 s standing, then the glide: take-off near fix 940.
  EXPECT_NEAR(static_cast<double>(f.detected.flights[0].first), 939, 12);
}

TEST(FlightDetect, CarRideIsNotAFlight) {
  const Loaded f = load_detected("car-ride.igc");
  ASSERT_EQ(f.detected.flights.size(), 1u);
  EXPECT_LT(f.detected.flights[0].last, 600u);
  EXPECT_TRUE(has_diag(f, "taken as a car ride, not a flight"));
}

TEST(FlightDetect, SignalLossInFlightIsOneFlight) {
  const Loaded f = load_detected("signal-loss.igc");
  ASSERT_EQ(f.detected.flights.size(), 1u);
  EXPECT_TRUE(has_diag(f,
                       "no fixes for 301 s (10:06:39 to 10:11:40) while flying, 3.0 km apart: "
                       "taken as signal loss, one flight"));
  EXPECT_GT(
      f.file.fixes[f.detected.flights[0].last].t_s - f.file.fixes[f.detected.flights[0].first].t_s,
      900);
}

TEST(FlightDetect, LandingDuringAGapEndsAtTheFirstFixAfterIt) {
  // Gliding, then the logger is silent for 20 minutes and comes back standing 8 km on: the pilot
  // landed in the gap (igc-xc-score counts that last position too, e.g. its discontinuity.igc).
  std::vector<optiline::xc::Fix> f;
  auto add = [&](std::int64_t t, double lon, double alt) {
    optiline::xc::Fix x;
    x.lat_deg = 46, x.lon_deg = lon, x.t_s = t, x.pressure_alt_m = alt,
    x.igc_line = static_cast<std::int64_t>(f.size()) + 1;
    f.push_back(x);
  };
  for (int k = 0; k < 60; ++k) add(k, 8.0, 1500);
  for (int k = 0; k < 300; ++k) add(60 + k, 8.0 + k * 1.3e-4, 1500 - k);
  for (int k = 0; k < 60; ++k) add(1560 + k, 8.15, 600);
  const auto d = optiline::xc::detect_flights(f, true);
  ASSERT_EQ(d.flights.size(), 1u);
  EXPECT_EQ(d.flights[0].last, 360u);
  bool said = false;
  for (const auto& x : d.diagnostics)
    said |= x.message.find("the flight ends at the first fix after the gap") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(FlightDetect, NoTakeoffMeansTheWholeTrack) {
  std::vector<optiline::xc::Fix> still(100);
  for (std::size_t i = 0; i < still.size(); ++i) {
    still[i].lat_deg = 46, still[i].lon_deg = 8, still[i].t_s = static_cast<std::int64_t>(i);
  }
  const auto d = optiline::xc::detect_flights(still, false);
  ASSERT_EQ(d.flights.size(), 1u);
  EXPECT_EQ(d.flights[0].first, 0u);
  EXPECT_EQ(d.flights[0].last, 99u);
  ASSERT_FALSE(d.diagnostics.empty());
  EXPECT_NE(d.diagnostics[0].message.find("no take-off detected"), std::string::npos);
}

TEST(FlightDetect, ExtentIsTheLargestDistance) {
  std::vector<optiline::xc::Fix> f(3);
  f[0].lat_deg = 0, f[0].lon_deg = 0;
  f[1].lat_deg = 0, f[1].lon_deg = 1;
  f[2].lat_deg = 0, f[2].lon_deg = 0.5;
  // One degree of longitude on the equator of the FAI sphere: 2 pi R / 360.
  EXPECT_NEAR(optiline::xc::segment_extent_km(f, 0, 2), 111.19492664, 1e-6);
}
