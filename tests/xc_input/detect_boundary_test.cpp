/** Take-off, landing, car-ride and gap-bridging thresholds of the flight detector
 *  (src/xc/flight_detect.hpp states them), each on both sides of its boundary, on tracks built
 *  to order: a fix every second, straight east at a set ground and vertical speed per leg. The
 *  20 s centred speed window smears each leg's edges by a few seconds; every pair below keeps a
 *  margin larger than that smear on each side of the threshold, so each pair fails if its
 *  threshold moves by the margin. */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "xc/flight.hpp"
#include "xc/flight_detect.hpp"

namespace {

using optiline::xc::detect_flights;
using optiline::xc::Fix;
using optiline::xc::FlightDetection;

constexpr double kLatDeg = 46;
constexpr double kEarthM = 6371000;  // the detector measures on the FAI sphere

/** A track made of legs at constant speed, one fix per second (or per `step_s`). */
class Track {
 public:
  /** `s` seconds at `ground_mps` eastward and `vertical_mps` up. */
  Track& leg(int s, double ground_mps, double vertical_mps = 0, int step_s = 1) {
    for (int k = 0; k < s; k += step_s) {
      add();
      x_m_ += ground_mps * step_s;
      alt_m_ += vertical_mps * step_s;
      t_s_ += step_s;
    }
    return *this;
  }
  /** `s` seconds circling (one full turn every `period_s`) at `ground_mps`, `vertical_mps` up. */
  Track& circle(int s, double ground_mps, double vertical_mps, double period_s = 30) {
    for (int k = 0; k < s; ++k) {
      add();
      const double h = 2 * std::numbers::pi * k / period_s;
      x_m_ += ground_mps * std::cos(h);
      y_m_ += ground_mps * std::sin(h);
      alt_m_ += vertical_mps;
      ++t_s_;
    }
    return *this;
  }
  /** No fixes for `s` seconds while covering `metres` east (signal loss). */
  Track& gap(int s, double metres) {
    t_s_ += s;
    x_m_ += metres;
    return *this;
  }
  FlightDetection detect() {
    add();  // the last leg's end point
    return detect_flights(fixes_, false);
  }
  std::int64_t t(std::size_t fix) const { return fixes_[fix].t_s; }

 private:
  void add() {
    Fix f;
    f.lat_deg = kLatDeg + y_m_ / kEarthM * 180 / std::numbers::pi;
    f.lon_deg =
        8 + x_m_ / (kEarthM * std::cos(kLatDeg * std::numbers::pi / 180)) * 180 / std::numbers::pi;
    f.gnss_alt_m = f.pressure_alt_m = alt_m_;
    f.t_s = t_s_;
    f.igc_line = static_cast<std::int64_t>(fixes_.size()) + 1;
    fixes_.push_back(f);
  }
  std::vector<Fix> fixes_;
  double x_m_ = 0, y_m_ = 0, alt_m_ = 1500;
  std::int64_t t_s_ = 36000;
};

bool says(const FlightDetection& d, const std::string& needle) {
  for (const auto& x : d.diagnostics) {
    if (x.message.find(needle) != std::string::npos) return true;
  }
  return false;
}

/** True when a take-off was found (not the whole-track fallback). */
bool took_off(const FlightDetection& d) { return !says(d, "no take-off detected"); }

}  // namespace

// Moving: window ground speed over 4 m/s. 4.5 m/s for 5 minutes is a flight; 3.5 m/s (neither
// moving nor still) never takes off.
TEST(DetectBoundary, GroundSpeedThresholdOfMoving) {
  Track fast;
  const auto d = fast.leg(100, 0).leg(300, 4.5).leg(100, 0).detect();
  ASSERT_TRUE(took_off(d));
  ASSERT_EQ(d.flights.size(), 1u);
  EXPECT_NEAR(static_cast<double>(fast.t(d.flights[0].first) - fast.t(0)), 100, 12);
  EXPECT_NEAR(static_cast<double>(fast.t(d.flights[0].last) - fast.t(0)), 400, 12);

  Track slow;
  EXPECT_FALSE(took_off(slow.leg(100, 0).leg(300, 3.5).leg(100, 0).detect()));
}

// Moving also when the window's net vertical speed exceeds 1.2 m/s (soaring on the spot):
// 1.4 m/s climb with no ground speed takes off, 1.0 m/s does not.
TEST(DetectBoundary, VerticalSpeedThresholdOfMoving) {
  Track climb;
  EXPECT_TRUE(took_off(climb.leg(100, 0).leg(300, 0, 1.4).leg(100, 0).detect()));
  Track lift;
  EXPECT_FALSE(took_off(lift.leg(100, 0).leg(300, 0, 1.0).leg(100, 0).detect()));
}

// Take-off needs 60 s of sustained moving fixes. At 8 m/s the window marks a fix moving once
// more than half its 20 s lies in the leg, so a leg of D s gives about D - 2 s of moving fixes:
// 70 s takes off, 52 s does not.
TEST(DetectBoundary, TakeoffNeedsSixtySecondsOfMoving) {
  Track longer;
  EXPECT_TRUE(took_off(longer.leg(100, 0).leg(70, 8).leg(100, 0).detect()));
  Track shorter;
  EXPECT_FALSE(took_off(shorter.leg(100, 0).leg(52, 8).leg(100, 0).detect()));
}

// On a sparse track (a fix every 25 s: take-off needs 3 intervals, 75 s) each moving fix holds
// the time nearer to it than to its neighbours. A 7 m/s glide over 4 intervals of 26 s gives 3
// moving fixes 52 s apart (a fix with one still step in its window averages 3.6 m/s), holding
// 78 s: a take-off. Over 3 intervals, 2 moving fixes 26 s apart hold 52 s: none. Counting only
// the time between the moving fixes misses the first; counting a whole interval either side
// takes off on the second.
TEST(DetectBoundary, SparseTakeoffCountsTheTimeEachMovingFixHolds) {
  Track four;
  const auto d = four.leg(500, 0, 0, 25).leg(104, 7, 0, 26).leg(500, 0, 0, 25).detect();
  ASSERT_TRUE(took_off(d));
  ASSERT_EQ(d.flights.size(), 1u);
  EXPECT_EQ(four.t(d.flights[0].first) - four.t(0), 475);  // the last still fix before
  Track three;
  EXPECT_FALSE(took_off(three.leg(500, 0, 0, 25).leg(78, 7, 0, 26).leg(500, 0, 0, 25).detect()));
}

// Landing needs 30 s of sustained still fixes (ground speed under 2.5 m/s in the window). A
// stop of D s between two 8 m/s legs gives about D - 8 s of still fixes (a fix is still once
// under 31% of its window is moving): a 48 s stop splits the track into two flights, a 28 s
// stop (a slow patch in the air) does not.
TEST(DetectBoundary, LandingNeedsThirtySecondsStill) {
  Track landed;
  const auto two = landed.leg(100, 0).leg(300, 8).leg(48, 0).leg(300, 8).leg(100, 0).detect();
  ASSERT_EQ(two.flights.size(), 2u);
  EXPECT_NEAR(static_cast<double>(landed.t(two.flights[0].last) - landed.t(0)), 400, 12);
  EXPECT_NEAR(static_cast<double>(landed.t(two.flights[1].first) - landed.t(0)), 448, 12);

  Track paused;
  const auto one = paused.leg(100, 0).leg(300, 8).leg(28, 0).leg(300, 8).leg(100, 0).detect();
  ASSERT_EQ(one.flights.size(), 1u);
  EXPECT_NEAR(static_cast<double>(paused.t(one.flights[0].last) - paused.t(0)), 728, 12);
}

namespace {

/** Flights detected in: still, a 300 s glide at 8 m/s, `s` seconds at `ground_mps` and
 *  `vertical_mps`, another such glide, still. */
std::size_t flights_around(int s, double ground_mps, double vertical_mps) {
  Track t;
  return t.leg(100, 0)
      .leg(300, 8)
      .leg(s, ground_mps, vertical_mps)
      .leg(300, 8)
      .leg(100, 0)
      .detect()
      .flights.size();
}

}  // namespace

// Still needs a window ground speed under 2.5 m/s: 60 s at 2 m/s between two glides (walking
// off the landing field) is a landing, 60 s at 3 m/s (a slow patch into wind) is not.
TEST(DetectBoundary, StillNeedsLittleGroundSpeed) {
  EXPECT_EQ(flights_around(60, 2, 0), 2u);
  EXPECT_EQ(flights_around(60, 3, 0), 1u);
}

// Still also needs the window's net vertical speed under 0.35 m/s: a 60 s stop while sinking
// at 0.5 m/s (a parachutal descent) is not a landing, the same stop at 0.2 m/s is.
TEST(DetectBoundary, StillNeedsLittleVerticalSpeed) {
  EXPECT_EQ(flights_around(60, 0, -0.2), 2u);
  EXPECT_EQ(flights_around(60, 0, -0.5), 1u);
}

// Car ride: never circling, median ground speed at least 10 m/s and level or climbing (net
// vertical speed over -0.3 m/s) at least half the time. 11 m/s level is a car; 9 m/s level, or
// 11 m/s sinking at 0.4 m/s, is a glide.
TEST(DetectBoundary, CarRideSpeedAndLevelThresholds) {
  Track car;
  const auto c = car.leg(100, 0).leg(600, 11, -0.2).leg(100, 0).detect();
  ASSERT_EQ(c.flights.size(), 1u);
  EXPECT_TRUE(c.flights[0].ground_travel);
  EXPECT_TRUE(says(c, "taken as a car ride, not a flight"));

  Track slower;
  const auto s = slower.leg(100, 0).leg(600, 9, -0.2).leg(100, 0).detect();
  ASSERT_EQ(s.flights.size(), 1u);
  EXPECT_FALSE(s.flights[0].ground_travel);

  Track sinking;
  const auto g = sinking.leg(100, 0).leg(600, 11, -0.4).leg(100, 0).detect();
  ASSERT_EQ(g.flights.size(), 1u);
  EXPECT_FALSE(g.flights[0].ground_travel);
}

// A gap in the fixes while flying is bridged (one flight) when the next fix lies within an hour
// and within 40 m/s of the last: 3500 s is bridged, 3700 s is not; over 600 s, 38 m/s is bridged,
// 42 m/s is not.
TEST(DetectBoundary, GapBridgedWithinAnHourAndFortyMetresPerSecond) {
  auto flights = [](int gap_s, double metres) {
    Track t;
    const auto d = t.leg(100, 0).leg(300, 8).gap(gap_s, metres).leg(300, 8).leg(100, 0).detect();
    return std::make_pair(d.flights.size(), says(d, "taken as signal loss, one flight"));
  };
  EXPECT_EQ(flights(3500, 20000), std::make_pair(std::size_t{1}, true));
  EXPECT_EQ(flights(3700, 20000), std::make_pair(std::size_t{2}, false));
  EXPECT_EQ(flights(600, 600 * 38.0), std::make_pair(std::size_t{1}, true));
  EXPECT_EQ(flights(600, 600 * 42.0), std::make_pair(std::size_t{2}, false));
}

// Ride-ups (src/xc/README.md §Ride-ups): net climb of 2 m/s or more from take-off to landing,
// climbing (window over 0.5 m/s) at least 80 % of the fixes, never circling. The still fixes at
// take-off and landing add about 20 s of no climb to each segment.
namespace {

/** A 5-minute glide (a flight: a track of nothing but ride-ups keeps them as flights), then a
 *  straight climb at `vertical_mps` for `climb_s` and `level_s` level, at 5 m/s. */
FlightDetection straight_climb(double vertical_mps, int climb_s, int level_s = 0) {
  Track t;
  t.leg(100, 0).leg(300, 8, -1).leg(100, 0);
  return t.leg(climb_s, 5, vertical_mps).leg(level_s, 5).leg(100, 0).detect();
}

bool ride_up(const FlightDetection& d) {
  return d.not_flights.size() == 1 && d.not_flights[0].ride_up &&
         d.not_flights[0].reason.find("ride up") == 0;
}

}  // namespace

// 2.2 m/s for 600 s nets about 2.1 m/s: a ride up; 1.8 m/s (1.7 net) is a flight (a glider
// climbing straight in strong ridge lift).
TEST(DetectBoundary, RideUpNetClimbThreshold) {
  const FlightDetection up = straight_climb(2.2, 600);
  EXPECT_TRUE(ride_up(up));
  EXPECT_TRUE(says(up, "taken as a ride up, not a flight"));
  const FlightDetection ridge = straight_climb(1.8, 600);
  EXPECT_TRUE(ridge.not_flights.empty());
  ASSERT_EQ(ridge.flights.size(), 2u);
  EXPECT_FALSE(ridge.flights[1].ride_up);
  EXPECT_EQ(ridge.flights[1].reason.find("a flight"), 0u);
}

// 700 s climbing at 4 m/s then 100 s level (climbing 87 % of the time, 3.4 m/s net) is a ride up;
// with 250 s level (74 %, still 2.9 m/s net) it is a flight: a glider glides between climbs.
TEST(DetectBoundary, RideUpClimbingShareThreshold) {
  EXPECT_TRUE(ride_up(straight_climb(4, 700, 100)));
  const FlightDetection glides = straight_climb(4, 700, 250);
  EXPECT_TRUE(glides.not_flights.empty());
  EXPECT_EQ(glides.flights.size(), 2u);
}

// The same 3 m/s climb for 600 s: straight it is a ride up, circling (a turn every 30 s) it is a
// thermal climb and a flight.
TEST(DetectBoundary, RideUpNeverCircles) {
  EXPECT_TRUE(ride_up(straight_climb(3, 600)));
  Track thermal;
  thermal.leg(100, 0).leg(300, 8, -1).leg(100, 0);
  const FlightDetection d = thermal.circle(600, 8, 3).leg(100, 0).detect();
  EXPECT_TRUE(d.not_flights.empty());
  ASSERT_EQ(d.flights.size(), 2u);
  EXPECT_NE(d.flights[1].reason.find("circling"), std::string::npos);
}

// The shape of a real multi-flight file whose ride back up was scored: a 80 s hop, a ride up at
// 5.6 m/s climbing about 350 m at 9 m/s ground speed (the largest extent of the three), and a
// 55-minute soaring flight circling in place between short glides. The ride up is no flight and
// the soaring flight, the longest, is the default.
TEST(DetectBoundary, MultiFlightFileScoresTheSoaringFlightNotTheRideUp) {
  Track t;
  t.leg(120, 0).leg(80, 6, -1.5).leg(120, 0);  // the hop
  t.leg(62, 9, 5.6).leg(120, 0);               // the ride up
  for (int k = 0; k < 11; ++k) {               // 11 x 300 s = 55 min soaring
    t.circle(240, 8, 1.5).leg(30, 8, -1).leg(30, -8, -1);
  }
  const FlightDetection d = t.leg(30, 6, -2).leg(120, 0).detect();
  ASSERT_EQ(d.flights.size(), 2u);
  ASSERT_EQ(d.not_flights.size(), 1u);
  EXPECT_TRUE(d.not_flights[0].ride_up);
  EXPECT_EQ(d.default_flight, 1u);
  const double soaring_s = static_cast<double>(t.t(d.flights[1].last) - t.t(d.flights[1].first));
  EXPECT_NEAR(soaring_s, 55 * 60 + 30, 40);
  const double hop_s = static_cast<double>(t.t(d.flights[0].last) - t.t(d.flights[0].first));
  EXPECT_NEAR(hop_s, 80, 25);
}

// A track of nothing but a ride up keeps it, as a flight (as car rides are kept), and says so.
TEST(DetectBoundary, OnlyARideUpIsKeptAsTheFlight) {
  Track t;
  const FlightDetection d = t.leg(100, 0).leg(600, 5, 3).leg(100, 0).detect();
  ASSERT_EQ(d.flights.size(), 1u);
  EXPECT_TRUE(d.flights[0].ride_up);
  EXPECT_TRUE(d.not_flights.empty());
  EXPECT_TRUE(says(d, "only car-ride-like or ride-up movement found: kept as flights"));
}
