// The ground under a flight (src/xc/README.md, "Terrain"): heights above ground on rasters whose
// heights are known in closed form (planes in WGS84 and in UTM, the UTM coordinates from
// GeographicLib, not GDAL), take-off and landing against the ground, fixes off the terrain, and an
// AGL airspace entered only where the ground rises under a level track.
#include <gtest/gtest.h>
#include <GeographicLib/UTMUPS.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "terrain/test_rasters.hpp"
#include "xc/airspace_check.hpp"
#include "xc/terrain_check.hpp"

namespace {

namespace fs = std::filesystem;
using optiline::model::XcScore;
using optiline::terrain::Terrain;
using optiline::terrain::testing::GridSpec;
using optiline::terrain::testing::write_raster;

fs::path dir() {
  const fs::path d = fs::path(OPTILINE_TEST_OUT) / "xc_terrain";
  fs::create_directories(d);
  return d;
}

// The WGS84 test area: 45.8-46.2 N, 6.8-7.6 E at 0.002 degrees.
GridSpec wgs84_grid() {
  GridSpec g;
  g.west = 6.8, g.north = 46.2, g.cell_x = 0.002, g.cell_y = 0.002, g.cols = 400, g.rows = 200;
  return g;
}

// Ground rising east: 200 m at 7.0 E, 1400 m at 7.4 E.
double rising(double lon, double lat) { return 200 + 3000 * (lon - 7.0) + 0 * lat; }

/** A level-ish flight of `n` fixes from (45.95, 7.02) east to (46.05, 7.38), one a second;
 *  altitude alt(i). Take-off and landing are the first and last fixes. */
XcScore flight(std::size_t n, const std::function<double(std::size_t)>& alt) {
  XcScore s;
  s.file = "synthetic.igc";
  s.date = "2026-06-01";
  for (std::size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    s.track.lat.push_back(45.95 + 0.1 * f);
    s.track.lon.push_back(7.02 + 0.36 * f);
    s.track.alt_m.push_back(alt(i));
    s.track.t_s.push_back(36000 + static_cast<std::int64_t>(i));
  }
  auto point = [&](std::size_t i) {
    optiline::model::XcPoint p;
    p.lat = s.track.lat[i], p.lon = s.track.lon[i], p.alt_m = s.track.alt_m[i];
    p.fix = static_cast<std::int64_t>(i);
    return p;
  };
  s.stats.takeoff = point(0);
  s.stats.landing = point(n - 1);
  return s;
}

std::size_t warnings_with(const XcScore& s, const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(s.diagnostics.begin(), s.diagnostics.end(),
                    [&](const auto& d) { return d.message.find(text) != std::string::npos; }));
}

TEST(XcTerrain, HeightAboveAPlaneInWgs84IsTheClosedForm) {
  const std::string path = (dir() / "plane-wgs84.tif").string();
  write_raster(path, "GTiff", wgs84_grid(), rising);
  const Terrain terrain({path});
  XcScore s = flight(301, [](std::size_t i) { return 1500.0 + 2.0 * static_cast<double>(i); });
  optiline::xc::check_score_terrain(s, &terrain);
  ASSERT_TRUE(s.terrain);
  ASSERT_EQ(s.track.ground_m.size(), 301u);
  double min_above = 1e300;
  for (std::size_t i = 0; i < 301; ++i) {
    const double ground = rising(s.track.lon[i], s.track.lat[i]);
    ASSERT_TRUE(s.track.ground_m[i]) << i;
    EXPECT_NEAR(*s.track.ground_m[i], ground, 0.05 + 1e-6) << i;  // rounded to 0.1 m
    min_above = std::min(min_above, s.track.alt_m[i] - ground);
  }
  // Ground 260 m at the start, 1340 m at the end: 1240 m and 760 m above it.
  ASSERT_TRUE(s.terrain->takeoff.above_ground_m && s.terrain->landing.above_ground_m);
  EXPECT_NEAR(*s.terrain->takeoff.ground_m, 260, 0.05 + 1e-6);
  EXPECT_NEAR(*s.terrain->takeoff.above_ground_m, 1240, 0.05 + 1e-6);
  EXPECT_NEAR(*s.terrain->landing.ground_m, 1340, 0.05 + 1e-6);
  EXPECT_NEAR(*s.terrain->landing.above_ground_m, 2100 - 1340, 0.05 + 1e-6);
  ASSERT_TRUE(s.terrain->min_above_ground_m);
  EXPECT_NEAR(*s.terrain->min_above_ground_m, min_above, 0.05 + 1e-6);
  EXPECT_NEAR(min_above, 760, 1e-6);
  EXPECT_EQ(s.terrain->fixes, 301);
  EXPECT_EQ(s.terrain->fixes_outside + s.terrain->fixes_no_data, 0);
  EXPECT_EQ(s.terrain->files, std::vector<std::string>{path});
  EXPECT_TRUE(s.terrain->skipped.empty());
  // Both terminal fixes are far above the ground: one warning each, none for the track.
  EXPECT_EQ(warnings_with(s, "take-off fix is 1240 m above"), 1u);
  EXPECT_EQ(warnings_with(s, "landing fix is 760 m above"), 1u);
  EXPECT_EQ(warnings_with(s, "below the ground"), 0u);
}

TEST(XcTerrain, HeightAboveAPlaneInUtmMatchesGeographicLibsProjection) {
  // z = 1000 + 0.01 (E - 350000) - 0.02 (N - 5090000) on a 50 m grid in UTM 32N.
  GridSpec g;
  g.epsg = 32632, g.west = 330000, g.north = 5110000, g.cell_x = 50, g.cell_y = 50;
  g.cols = 1000, g.rows = 500;
  const auto plane = [](double e, double n) {
    return 1000 + 0.01 * (e - 350000) - 0.02 * (n - 5090000);
  };
  const std::string path = (dir() / "plane-utm.tif").string();
  write_raster(path, "GTiff", g, plane);
  const Terrain terrain({path});
  XcScore s = flight(101, [](std::size_t) { return 2000.0; });
  optiline::xc::check_score_terrain(s, &terrain);
  for (std::size_t i = 0; i < 101; ++i) {
    int zone = 0;
    bool north = true;
    double e = 0, n = 0;
    GeographicLib::UTMUPS::Forward(s.track.lat[i], s.track.lon[i], zone, north, e, n, 32);
    ASSERT_TRUE(s.track.ground_m[i]) << i;
    EXPECT_NEAR(*s.track.ground_m[i], plane(e, n), 0.05 + 1e-4) << i;
  }
}

TEST(XcTerrain, TakeoffAndLandingAreComparedWithTheGround) {
  const std::string path = (dir() / "take-off.tif").string();
  write_raster(path, "GTiff", wgs84_grid(), rising);
  const Terrain terrain({path});
  // 7 m above the ground at take-off (no warning), 150 m below it at landing (a warning).
  const std::size_t n = 101;
  XcScore s = flight(n, [&](std::size_t i) {
    return i == 0 ? 260.0 + 7 : i == n - 1 ? 1340.0 - 150 : 2000.0;
  });
  optiline::xc::check_score_terrain(s, &terrain);
  EXPECT_NEAR(*s.terrain->takeoff.above_ground_m, 7, 0.05 + 1e-6);
  EXPECT_NEAR(*s.terrain->landing.above_ground_m, -150, 0.05 + 1e-6);
  EXPECT_EQ(warnings_with(s, "take-off fix"), 0u);
  EXPECT_EQ(warnings_with(s, "landing fix is 150 m below the ground"), 1u);
  // The landing fix is 150 m under the ground: beyond the 60 m margin, the only such fix.
  EXPECT_EQ(s.terrain->fixes_below_ground, 1);
  EXPECT_NEAR(*s.terrain->min_above_ground_m, -150, 0.05 + 1e-6);
}

TEST(XcTerrain, FixesOffTheTerrainAreUnknownAndCounted) {
  // A raster west of 7.2 E, with one no-data cell under a fix: the fixes east of it are outside.
  GridSpec g = wgs84_grid();
  g.cols = 200;  // 6.8 to 7.2 E
  g.nodata = -9999;
  XcScore s = flight(37, [](std::size_t) { return 2500.0; });
  // Fix 5 is at lon 7.07, lat 45.9639: cell column (7.07 - 6.8) / 0.002 - 0.5 = 134.5, row
  // (46.2 - 45.96389) / 0.002 - 0.5 = 117.6: its four cells are columns 134-135, rows 117-118.
  const std::string path = (dir() / "half.tif").string();
  write_raster(path, "GTiff", g, rising, {{135, 118}});
  const Terrain terrain({path});
  optiline::xc::check_score_terrain(s, &terrain);
  std::int64_t known = 0, outside_expected = 0;
  for (std::size_t i = 0; i < 37; ++i) {
    const bool west = s.track.lon[i] < 7.2 - 0.001;  // within the outermost cell centres
    outside_expected += !west;
    if (west && i != 5) {
      ASSERT_TRUE(s.track.ground_m[i]) << i;
      ++known;
    } else {
      EXPECT_FALSE(s.track.ground_m[i]) << i;
    }
  }
  EXPECT_EQ(s.terrain->fixes_outside, outside_expected);
  EXPECT_EQ(s.terrain->fixes_no_data, 1);
  EXPECT_EQ(known + outside_expected + 1, 37);
  EXPECT_GT(outside_expected, 10);
  EXPECT_EQ(warnings_with(s, std::to_string(outside_expected + 1) + " of 37 fixes have no ground"),
            1u);
  EXPECT_FALSE(s.terrain->landing.ground_m);  // the landing is east of the raster
  // A raster under none of the fixes is an input error naming it.
  GridSpec far = wgs84_grid();
  far.west = 10, far.north = 50;
  const std::string far_path = (dir() / "far.tif").string();
  write_raster(far_path, "GTiff", far, rising);
  const Terrain far_terrain({far_path});
  XcScore t = flight(11, [](std::size_t) { return 2500.0; });
  try {
    optiline::xc::check_score_terrain(t, &far_terrain);
    ADD_FAILURE() << "no error";
  } catch (const optiline::core::InputError& e) {
    EXPECT_EQ(e.where(), far_path);
    EXPECT_NE(std::string(e.what()).find("no ground height under any of the 11 fixes"),
              std::string::npos)
        << e.what();
  }
}

TEST(XcTerrain, WithoutATerrainEverythingItSkipsIsSaid) {
  XcScore s = flight(11, [](std::size_t) { return 2500.0; });
  optiline::xc::check_score_terrain(s, nullptr);
  ASSERT_TRUE(s.terrain);
  EXPECT_TRUE(s.terrain->files.empty());
  EXPECT_TRUE(s.track.ground_m.empty());
  for (const char* part : {"ground under the fixes", "height above ground", "take-off and landing",
                           "AGL/ASFC airspace"}) {
    EXPECT_NE(s.terrain->skipped.find(part), std::string::npos) << part;
  }
}

/** An OpenAir file with one airspace over the whole test area: GND to 500 m AGL. */
std::string agl_airspace_file() {
  const std::string path = (dir() / "agl.txt").string();
  std::ofstream(path) << "AC R\nAN LOW FLYING ZONE\nAL GND\nAH 500M AGL\n"
                         "DP 45:30:00 N 006:30:00 E\nDP 46:30:00 N 006:30:00 E\n"
                         "DP 46:30:00 N 008:00:00 E\nDP 45:30:00 N 008:00:00 E\n";
  return path;
}

optiline::model::XcAirspaceCheck check(const XcScore& s, const Terrain* terrain,
                                       std::vector<optiline::model::XcDiagnostic>& diags) {
  optiline::xc::AirspaceCheckOptions o;
  if (terrain) o.ground = optiline::xc::ground_elevation(*terrain);
  const auto set = optiline::xc::read_airspace_files({agl_airspace_file()});
  return optiline::xc::check_airspace(set, s.track, s.date, o, diags);
}

TEST(XcTerrain, AglAirspaceIsEnteredOnlyWhereTheGroundRises) {
  // Level at 1500 m: under the 500 m AGL ceiling where the ground is above 1000 m, i.e. east of
  // 7.26667 E. 451 fixes from 7.02 to 7.38 E: fix i is at 7.02 + 0.0008 i, so fixes 309 (7.2672)
  // to 450 are inside: 142 fixes, one entry, deepest 1340 + 500 - 1500 = 340 m at the last fix.
  const std::size_t n = 451;
  const XcScore s = flight(n, [](std::size_t) { return 1500.0; });
  std::vector<optiline::model::XcDiagnostic> diags;
  const auto none = check(s, nullptr, diags);
  ASSERT_EQ(none.skipped.size(), 1u);
  EXPECT_NE(none.skipped[0].reason.find("needs a terrain"), std::string::npos);
  EXPECT_TRUE(none.violations.empty());

  const std::string flat_path = (dir() / "flat.tif").string();
  write_raster(flat_path, "GTiff", wgs84_grid(), [](double, double) { return 200.0; });
  const Terrain flat({flat_path});
  const auto on_flat = check(s, &flat, diags);
  EXPECT_TRUE(on_flat.violations.empty());  // 1300 m above a flat ground: above the ceiling
  EXPECT_TRUE(on_flat.skipped.empty());

  const std::string path = (dir() / "rising.tif").string();
  write_raster(path, "GTiff", wgs84_grid(), rising);
  const Terrain hill({path});
  const auto on_hill = check(s, &hill, diags);
  ASSERT_EQ(on_hill.violations.size(), 1u);
  const auto& v = on_hill.violations[0];
  std::size_t first = n;
  std::int64_t inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (rising(s.track.lon[i], s.track.lat[i]) + 500 > 1500) {
      first = std::min(first, i);
      ++inside;
    }
  }
  EXPECT_EQ(first, 309u);
  EXPECT_EQ(inside, 142);
  EXPECT_EQ(v.fixes_inside, inside);
  EXPECT_EQ(v.entries, 1);
  EXPECT_EQ(v.enter_utc, "2026-06-01T10:05:09Z");  // 36000 + 309 s
  ASSERT_TRUE(v.max_vertical_inside_m);
  EXPECT_NEAR(*v.max_vertical_inside_m, 340, 0.05 + 1e-6);
  EXPECT_TRUE(on_hill.skipped.empty());

  // A terrain that ends at 7.3 E leaves the fixes east of it unjudged, and says how many.
  GridSpec west = wgs84_grid();
  west.cols = 250;  // 6.8 to 7.3 E: centres to 7.299
  const std::string west_path = (dir() / "rising-west.tif").string();
  write_raster(west_path, "GTiff", west, rising);
  const Terrain part({west_path});
  const auto on_part = check(s, &part, diags);
  std::int64_t judged = 0, unknown = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.track.lon[i] > 7.299) {
      ++unknown;
    } else if (rising(s.track.lon[i], s.track.lat[i]) > 1000) {
      ++judged;
    }
  }
  ASSERT_EQ(on_part.violations.size(), 1u);
  EXPECT_EQ(on_part.violations[0].fixes_inside, judged);
  ASSERT_EQ(on_part.skipped.size(), 1u);
  EXPECT_NE(on_part.skipped[0].reason.find(std::to_string(unknown) + " of the 451 fixes"),
            std::string::npos)
      << on_part.skipped[0].reason;
}

}  // namespace
