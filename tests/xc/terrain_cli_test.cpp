// `optiline xc|report|batch xc --terrain` as a user runs them, on a plane raster written here with
// GDAL's API: the ground under every fix and at take-off and landing against the plane's closed
// form at the JSON's own positions, an AGL airspace counted independently, what is said without a
// terrain, and exit 2 naming the raster with no output file for bad rasters.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"
#include "terrain/test_rasters.hpp"

namespace {

namespace fs = std::filesystem;
using optiline::terrain::testing::GridSpec;
using optiline::terrain::testing::write_raster;
using optiline::test::batch_flight_score;
using optiline::test::out_dir;
using optiline::test::run_optiline;
using optiline::test::slurp;

const std::string kIgc = std::string(OPTILINE_SOURCE_DIR) + "/examples/sim-fai-triangle-seed7.igc";

double plane(double lon, double lat) { return 300 + 400 * (lon - 7) + 600 * (lat - 45.5); }

/** A WGS84 raster over 45.5-46.5 N, 7.0-8.2 E (the seed-7 flight is near 45.98 N 7.48 E). */
std::string plane_raster(const fs::path& d, int epsg = 4326, double west = 7.0) {
  GridSpec g;
  g.west = west, g.north = 46.5, g.cell_x = 0.002, g.cell_y = 0.002, g.cols = 600, g.rows = 500;
  g.epsg = epsg;
  const std::string path = (d / ("plane-" + std::to_string(epsg) + ".tif")).string();
  write_raster(path, "GTiff", g, plane);
  return path;
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

TEST(XcTerrainCli, GroundUnderEveryFixTakeoffLandingAndAnAglAirspace) {
  const fs::path d = out_dir("xc-terrain");
  const std::string dem = plane_raster(d);
  const std::string air = (d / "agl.txt").string();
  std::ofstream(air) << "AC R\nAN AGL BAND\nAL GND\nAH 1500M AGL\n"
                        "DP 45:30:00 N 007:00:00 E\nDP 46:30:00 N 007:00:00 E\n"
                        "DP 46:30:00 N 008:10:00 E\nDP 45:30:00 N 008:10:00 E\n";
  const fs::path out = d / "score.json";
  ASSERT_EQ(run_optiline({"xc", kIgc, "--track", "--summary", "--terrain", dem, "--airspace", air,
                          "-o", out.string()},
                         d / "log.txt"),
            0)
      << slurp(d / "log.txt");
  const auto j = read_json(out);
  const auto& t = j["track"];
  ASSERT_EQ(t["ground_m"].size(), t["lat"].size());
  std::int64_t under_ceiling = 0, entries = 0;
  bool prev = false;
  for (std::size_t i = 0; i < t["lat"].size(); ++i) {
    const double g = plane(t["lon"][i].get<double>(), t["lat"][i].get<double>());
    ASSERT_NEAR(t["ground_m"][i].get<double>(), g, 0.05 + 1e-6) << i;
    const bool in = t["alt_m"][i].get<double>() < g + 1500;
    under_ceiling += in;
    entries += in && !prev;
    prev = in;
  }
  const auto& ter = j["terrain"];
  EXPECT_EQ(ter["files"], nlohmann::json::array({dem}));
  EXPECT_EQ(ter["fixes_outside"], 0);
  EXPECT_EQ(ter["fixes_no_data"], 0);
  for (const char* end : {"takeoff", "landing"}) {
    const auto& p = j["stats"][end];
    const double g = plane(p["lon"].get<double>(), p["lat"].get<double>());
    EXPECT_NEAR(ter[end]["ground_m"].get<double>(), g, 0.05 + 1e-6) << end;
    EXPECT_NEAR(ter[end]["above_ground_m"].get<double>(), p["alt_m"].get<double>() - g, 0.05 + 1e-6)
        << end;
  }
  const std::string log = slurp(d / "log.txt");
  EXPECT_NE(log.find("terrain  Ground from " + dem + ": take-off "), std::string::npos) << log;
  // The AGL ceiling is judged over the plane: the fixes under it, counted here.
  ASSERT_GT(under_ceiling, 0);
  ASSERT_LT(under_ceiling, static_cast<std::int64_t>(t["lat"].size()));
  const auto& a = j["airspace"];
  EXPECT_TRUE(a["skipped"].empty()) << a["skipped"].dump();
  ASSERT_EQ(a["violations"].size(), 1u);
  EXPECT_EQ(a["violations"][0]["fixes_inside"].get<std::int64_t>(), under_ceiling);
  EXPECT_EQ(a["violations"][0]["entries"].get<std::int64_t>(), entries);
  // Without the terrain the same airspace is skipped, and the ground is said to be skipped.
  const fs::path bare = d / "bare.json";
  ASSERT_EQ(
      run_optiline({"xc", kIgc, "--track", "--summary", "--airspace", air, "-o", bare.string()},
                   d / "bare.txt"),
      0);
  const auto b = read_json(bare);
  EXPECT_TRUE(b["track"]["ground_m"].empty());
  EXPECT_TRUE(b["terrain"]["files"].empty());
  EXPECT_NE(b["terrain"]["skipped"].get<std::string>().find("no terrain given"), std::string::npos);
  EXPECT_TRUE(b["airspace"]["violations"].empty());
  ASSERT_EQ(b["airspace"]["skipped"].size(), 1u);
  const std::string bare_log = slurp(d / "bare.txt");
  EXPECT_NE(bare_log.find("terrain  no terrain given (--terrain FILE)"), std::string::npos)
      << bare_log;
  EXPECT_NE(bare_log.find("skipped   AGL BAND: AGL/ASFC limit (1500M AGL) needs a terrain"),
            std::string::npos)
      << bare_log;
}

TEST(XcTerrainCli, BadRastersExitTwoNamingTheFileAndWriteNothing) {
  const fs::path d = out_dir("xc-terrain-bad");
  const std::string text = (d / "notes.tif").string();
  std::ofstream(text) << "not a raster\n";
  const std::string no_crs = plane_raster(d, 0);
  const std::string far = plane_raster(d, 4326, 12.0);  // 12-13.2 E: under none of the fixes
  for (const auto& [dem, why] : {std::pair<std::string, std::string>{text, ""},
                                 {no_crs, "coordinate reference system"},
                                 {far, "no ground height under any of the"},
                                 {(d / "missing.tif").string(), ""}}) {
    SCOPED_TRACE(dem);
    const fs::path out = d / "score.json", geo = d / "track.geojson";
    fs::remove(out);
    fs::remove(geo);
    EXPECT_EQ(
        run_optiline({"xc", kIgc, "--terrain", dem, "-o", out.string(), "--geojson", geo.string()},
                     d / "log.txt"),
        2);
    const std::string log = slurp(d / "log.txt");
    EXPECT_NE(log.find(dem), std::string::npos) << log;
    EXPECT_NE(log.find(why), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(geo));
  }
}

TEST(XcTerrainCli, ReportAndBatchCarryTheGround) {
  const fs::path d = out_dir("xc-terrain-report");
  const std::string dem = plane_raster(d);
  ASSERT_EQ(
      run_optiline({"report", kIgc, "--terrain", dem, "-o", (d / "r").string()}, d / "log.txt"), 0)
      << slurp(d / "log.txt");
  const std::string html = slurp(d / "r" / "report.html");
  EXPECT_NE(html.find("Ground from " + dem + ": take-off "), std::string::npos);
  ASSERT_EQ(run_optiline({"report", kIgc, "-o", (d / "plain").string()}, d / "log2.txt"), 0);
  EXPECT_NE(slurp(d / "plain" / "report.html").find("no terrain given (--terrain FILE)"),
            std::string::npos);
  ASSERT_EQ(
      run_optiline({"batch", "xc", kIgc, "--track", "--terrain", dem, "-o", (d / "b").string()},
                   d / "log3.txt"),
      0)
      << slurp(d / "log3.txt");
  const std::string score = batch_flight_score(d / "b");
  ASSERT_FALSE(score.empty());
  const auto j = nlohmann::json::parse(score);
  EXPECT_EQ(j["terrain"]["files"], nlohmann::json::array({dem}));
  ASSERT_FALSE(j["track"]["ground_m"].empty());
  EXPECT_NEAR(j["track"]["ground_m"][0].get<double>(),
              plane(j["track"]["lon"][0].get<double>(), j["track"]["lat"][0].get<double>()),
              0.05 + 1e-6);
}

}  // namespace
