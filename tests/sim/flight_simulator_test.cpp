/** The flight simulator: deterministic per seed, its flights parse without warnings and are
 *  detected as one flight, defects appear exactly as asked, and the committed examples are what
 *  their documented commands make. */
#include "sim/flight_simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "geo/earth.hpp"
#include "xc/flight.hpp"
#include "xc/flight_detect.hpp"

namespace fs = std::filesystem;
using optiline::sim::CourseKind;
using optiline::sim::SimConfig;
using optiline::xc::IgcFile;

namespace {

std::size_t count(const IgcFile& f, const std::string& needle, const std::string& severity = "") {
  return static_cast<std::size_t>(
      std::count_if(f.diagnostics.begin(), f.diagnostics.end(), [&](const auto& d) {
        return d.message.find(needle) != std::string::npos &&
               (severity.empty() || optiline::model::json_name(d.severity) == severity);
      }));
}

std::size_t warnings(const IgcFile& f) {
  return static_cast<std::size_t>(std::count_if(
      f.diagnostics.begin(), f.diagnostics.end(),
      [](const auto& d) { return d.severity == optiline::model::XcSeverity::kWarning; }));
}

SimConfig config(CourseKind k, std::uint64_t seed) {
  SimConfig c;
  c.course = k;
  c.seed = seed;
  return c;
}

}  // namespace

TEST(FlightSimulator, DeterministicPerSeed) {
  for (CourseKind k : {CourseKind::kFaiTriangle, CourseKind::kFreeDistance}) {
    const auto a = optiline::sim::simulate_flight(config(k, 42));
    const auto b = optiline::sim::simulate_flight(config(k, 42));
    const auto c = optiline::sim::simulate_flight(config(k, 43));
    EXPECT_EQ(a.igc, b.igc);
    EXPECT_NE(a.igc, c.igc);
  }
}

TEST(FlightSimulator, EveryCourseParsesCleanAsOneFlight) {
  for (CourseKind k : {CourseKind::kFaiTriangle, CourseKind::kFlatTriangle,
                       CourseKind::kOutAndReturn, CourseKind::kFreeDistance}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(std::string(optiline::sim::course_kind_name(k)) + " seed " +
                   std::to_string(seed));
      const auto sim = optiline::sim::simulate_flight(config(k, seed));
      const IgcFile f = optiline::xc::parse_igc(sim.igc, "sim.igc");
      EXPECT_EQ(warnings(f), 0u);
      EXPECT_EQ(static_cast<std::int64_t>(f.fixes.size()), sim.fixes);
      EXPECT_EQ(optiline::xc::detect_flights(f).flights.size(), 1u);
      EXPECT_EQ(f.pilot, "Simulated Pilot");
      EXPECT_EQ(f.date, "2022-07-16");
      EXPECT_EQ(f.g_record, "absent");
      EXPECT_GT(f.fixes.front().fxa_m, 0);
      EXPECT_GT(f.fixes.front().siu, 0);
      // 1 s fixes throughout.
      for (std::size_t i = 1; i < f.fixes.size(); ++i)
        ASSERT_EQ(f.fixes[i].t_s - f.fixes[i - 1].t_s, 1);
      // The pilot went round the course: every planned turnpoint was passed within 300 m.
      for (const auto& tp : sim.turnpoints) {
        double best_km = 1e9;
        for (const auto& x : f.fixes) {
          best_km =
              std::min(best_km, optiline::geo::sphere_distance_km(tp, {x.lat_deg, x.lon_deg}));
        }
        EXPECT_LT(best_km, 0.3);
      }
      // Closed courses come back near launch; the flight lands at the valley altitude.
      const auto seg = optiline::xc::detect_flights(f).flights[0];
      EXPECT_NEAR(f.fixes[seg.last].pressure_alt_m, 700, 60);
      if (k != CourseKind::kFreeDistance) {
        EXPECT_LT(optiline::geo::sphere_distance_km(
                      {f.fixes[seg.first].lat_deg, f.fixes[seg.first].lon_deg},
                      {f.fixes[seg.last].lat_deg, f.fixes[seg.last].lon_deg}),
                  1.5);
      }
    }
  }
}

TEST(FlightSimulator, FaiTriangleIsFaiAndFlatIsNot) {
  auto min_leg_fraction = [](const optiline::sim::SimFlight& s) {
    const auto& t = s.turnpoints;
    const double a = optiline::geo::sphere_distance_km(t[0], t[1]);
    const double b = optiline::geo::sphere_distance_km(t[1], t[2]);
    const double c = optiline::geo::sphere_distance_km(t[2], t[0]);
    return std::min({a, b, c}) / (a + b + c);
  };
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto fai = optiline::sim::simulate_flight(config(CourseKind::kFaiTriangle, seed));
    const auto flat = optiline::sim::simulate_flight(config(CourseKind::kFlatTriangle, seed));
    ASSERT_EQ(fai.turnpoints.size(), 3u);
    EXPECT_GE(min_leg_fraction(fai), 0.29);
    EXPECT_LT(min_leg_fraction(flat), 0.24);
  }
}

TEST(FlightSimulator, DefectsAppearAsAsked) {
  SimConfig c = config(CourseKind::kOutAndReturn, 9);
  c.defects.duplicate_fixes = c.defects.spike = c.defects.v_fix = c.defects.midnight_rollover =
      true;
  const auto sim = optiline::sim::simulate_flight(c);
  const IgcFile f = optiline::xc::parse_igc(sim.igc, "defects.igc");
  const std::size_t dups = static_cast<std::size_t>(sim.fixes) - f.fixes.size() - 1 - 3;
  EXPECT_GT(dups, 10u);
  EXPECT_EQ(f.spikes.size(), 1u);
  EXPECT_EQ(count(f, "speed spike", "warning"), 1u);
  EXPECT_EQ(count(f, "fix marked V"), 3u);
  EXPECT_EQ(count(f, "midnight rollover"), 1u);
  EXPECT_GT(f.fixes.back().t_s, 86400);
  // The spike is the only warning.
  EXPECT_EQ(warnings(f), 1u);
  EXPECT_EQ(optiline::xc::detect_flights(f).flights.size(), 1u);
}

TEST(FlightSimulator, RefusesBadConfig) {
  SimConfig c;
  c.size_km = 0.5;
  EXPECT_THROW(optiline::sim::simulate_flight(c), optiline::core::InputError);
  c = SimConfig{};
  c.wind_mps = 12;
  EXPECT_THROW(optiline::sim::simulate_flight(c), optiline::core::InputError);
  c = SimConfig{};
  c.date = "16.07.2022";
  EXPECT_THROW(optiline::sim::simulate_flight(c), optiline::core::InputError);
  EXPECT_THROW(optiline::sim::parse_course_kind("square"), optiline::core::InputError);
  EXPECT_EQ(optiline::sim::parse_course_kind("out-and-return"), CourseKind::kOutAndReturn);
}

TEST(FlightSimulator, SizesStayExampleSized) {
  for (CourseKind k : {CourseKind::kFaiTriangle, CourseKind::kFlatTriangle,
                       CourseKind::kOutAndReturn, CourseKind::kFreeDistance}) {
    for (std::uint64_t seed : {3u, 5u, 7u, 11u}) {
      const auto sim = optiline::sim::simulate_flight(config(k, seed));
      std::printf("%s seed %2llu: %6lld fixes %7zu bytes, planned %.1f km\n",
                  std::string(optiline::sim::course_kind_name(k)).c_str(),
                  static_cast<unsigned long long>(seed), static_cast<long long>(sim.fixes),
                  sim.igc.size(), sim.planned_km);
      EXPECT_LT(sim.igc.size(), 500u * 1024);
      EXPECT_GT(sim.fixes, 1000);
    }
  }
}

TEST(FlightSimulator, CommittedExamplesAreReproducible) {
  // examples/README-flights.md: `optiline simulate-flight --course C --seed N -o FILE`.
  const struct {
    const char* file;
    CourseKind course;
    std::uint64_t seed;
  } kExamples[] = {{"sim-fai-triangle-seed7.igc", CourseKind::kFaiTriangle, 7},
                   {"sim-flat-triangle-seed3.igc", CourseKind::kFlatTriangle, 3},
                   {"sim-out-and-return-seed11.igc", CourseKind::kOutAndReturn, 11},
                   {"sim-free-distance-seed5.igc", CourseKind::kFreeDistance, 5}};
  for (const auto& e : kExamples) {
    SCOPED_TRACE(e.file);
    const fs::path p = fs::path(OPTILINE_SOURCE_DIR) / "examples" / e.file;
    ASSERT_TRUE(fs::exists(p));
    const std::string committed = optiline::core::read_file(p, 1 << 20);
    // A mismatch means the simulator changed: regenerate with the commands in README-flights.md.
    EXPECT_TRUE(committed == optiline::sim::simulate_flight(config(e.course, e.seed)).igc);
    const IgcFile f = optiline::xc::read_igc(p);
    EXPECT_EQ(warnings(f), 0u);
    EXPECT_EQ(optiline::xc::detect_flights(f).flights.size(), 1u);
  }
}
