// The terrain grid a result carries for the plates (model::SkiTerrainGrid, src/ski/README.md
// §Terrain): filled on a terrain course, absent on a plane, its heights those of the ground, its
// JSON round-tripping; and the committed rolling hill of the terrain goldens regenerating from
// its formula (tests/render/terrain/README.md).
#include <gtest/gtest.h>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/atomic_file.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "tests/ski/ski_test_support.hpp"
#include "tests/terrain/test_rasters.hpp"

namespace optiline::ski {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;
const fs::path kHillDir = fs::path(OPTILINE_SOURCE_DIR) / "tests" / "render" / "terrain";

/** The rolling hill of tests/render/terrain/gs-terrain.json, in its course frame (x across, y
 *  down the fall line, horizontal metres): a 15 deg pitch with rolls of 0.8 m every 40 m (+-7
 *  deg), a side slope of 0.06 rising to the skier's right and a 1.6 m knoll at (6, 75); to 1/64
 *  m, so the ASCII grid prints short exact numbers. */
double hill_height_m(double x, double y) {
  const double h = 1800 - std::tan(15 * kDeg) * y + 0.8 * std::sin(2 * M_PI * y / 40) + 0.06 * x +
                   1.6 * std::exp(-((x - 6) * (x - 6) + (y - 75) * (y - 75)) / 150);
  return std::round(h * 64) / 64;
}

/** Writes the hill as `name`.asc (+ .prj) in `dir`: WGS84, 3e-5 degree cells around the start
 *  (47.21 N, 11.4 E; fall line bearing 160 deg), heights from the cell centre's course
 *  coordinates by GeographicLib's LocalCartesian. */
void write_hill(const fs::path& dir, const std::string& name) {
  const double lat0 = 47.21, lon0 = 11.4, bearing = 160;
  const GeographicLib::LocalCartesian enu(lat0, lon0, 0);
  const double sb = std::sin(bearing * kDeg), cb = std::cos(bearing * kDeg);
  terrain::testing::GridSpec g;
  g.cell_x = g.cell_y = 3e-5;
  g.west = 11.3994;
  g.north = 47.2103;
  g.cols = 67;
  g.rows = 60;
  g.epsg = 4326;
  terrain::testing::write_raster((dir / (name + ".asc")).string(), "AAIGrid", g,
                                 [&](double lon, double lat) {
                                   double e = 0, n = 0, u = 0;
                                   enu.Forward(lat, lon, 0, e, n, u);
                                   // y along the bearing, x along bearing + 90 degrees.
                                   return hill_height_m(e * cb - n * sb, e * sb + n * cb);
                                 });
}

TEST(TerrainGrid, CommittedHillRegenerates) {
  // Break seen: the knoll's height 1.6 -> 1.7 m: the regenerated grid differs from the commit.
  const fs::path out = fs::path(OPTILINE_TEST_OUT) / "hill";
  fs::create_directories(out);
  write_hill(out, "hill");
  for (const char* ext : {".asc", ".prj"}) {
    const std::string made = core::read_file(out / (std::string("hill") + ext), 1 << 22);
    const std::string committed = core::read_file(kHillDir / (std::string("hill") + ext), 1 << 22);
    EXPECT_EQ(made, committed) << "tests/render/terrain/hill" << ext
                               << " is not what its formula writes (" << (out / "hill").string()
                               << ext
                               << "); re-run the goldens' recipe if the hill changed on "
                                  "purpose";
  }
}

TEST(TerrainGrid, HoldsTheGroundOfATerrainCourseAndRoundTrips) {
  // Break seen: plate_grid's heights taken at (x0 + r dx, y0 + c dy) (axes swapped): the
  // heights off the formula by metres.
  const Course hill = load_course((kHillDir / "gs-terrain.json").string());
  const model::SkiResult r = solve_course(hill, test::serial_options(10, 1));
  ASSERT_TRUE(r.terrain);
  const model::SkiTerrainGrid& g = *r.terrain;
  EXPECT_LE(std::max(g.cols, g.rows), model::kSkiTerrainGridMaxNodes);
  EXPECT_GE(std::min(g.cols, g.rows), 2);
  ASSERT_EQ(g.z_m.size(), static_cast<std::size_t>(g.cols) * g.rows);
  // The grid spans the corridor from the start to the finish, on square cells.
  EXPECT_DOUBLE_EQ(g.x0_m, -15);
  EXPECT_DOUBLE_EQ(g.y0_m, 0);
  EXPECT_NEAR(g.x0_m + (g.cols - 1) * g.dx_m, 15, 1e-9);
  EXPECT_NEAR(g.y0_m + (g.rows - 1) * g.dy_m, 130, 1e-9);
  EXPECT_NEAR(g.dx_m / g.dy_m, 1, 0.05);
  // Heights: the formula's, relative to the start's (the DEM's cells of ~2.3 x 3.3 m bend the
  // bilinear ground off the formula by centimetres; the knoll's top by a few more).
  EXPECT_NEAR(g.base_m, hill_height_m(0, 0), 0.05);
  double worst = 0;
  for (int row = 0; row < g.rows; ++row) {
    for (int c = 0; c < g.cols; ++c) {
      const double x = g.x0_m + c * g.dx_m, y = g.y0_m + row * g.dy_m;
      const double z = g.z_m[static_cast<std::size_t>(row) * g.cols + c];
      worst = std::max(worst, std::abs(g.base_m + z - hill_height_m(x, y)));
    }
  }
  EXPECT_LT(worst, 0.15);
  // JSON: written, and read back to the same grid.
  const nlohmann::json j = r;
  ASSERT_TRUE(j.contains("terrain"));
  const auto back = j.get<model::SkiResult>();
  ASSERT_TRUE(back.terrain);
  EXPECT_EQ(back.terrain->z_m, g.z_m);
  EXPECT_EQ(back.terrain->cols, g.cols);
  EXPECT_EQ(back.terrain->rows, g.rows);
  EXPECT_EQ(back.terrain->dx_m, g.dx_m);
  EXPECT_EQ(back.terrain->base_m, g.base_m);
  EXPECT_EQ(nlohmann::json(back).dump(), j.dump());
}

TEST(TerrainGrid, IsAbsentOnAPlaneCourse) {
  // Break seen: the result JSON written with OPTILINE_JSON_TYPE (terrain: null on a plane).
  const Course plane = test::course_from(
      "\"slope_deg\": 15, \"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, "
      "\"y\": 0}, \"gates\": [{\"x\": 3, \"y\": 20, \"pass\": \"right\"}], \"finish\": "
      "{\"x_min\": -10, \"x_max\": 10, \"y\": 40}");
  const model::SkiResult r = solve_course(plane, test::serial_options(8, 1));
  EXPECT_FALSE(r.terrain);
  const nlohmann::json j = r;
  EXPECT_FALSE(j.contains("terrain")) << j["terrain"].dump();
  EXPECT_FALSE(j.get<model::SkiResult>().terrain);
}

}  // namespace
}  // namespace optiline::ski
