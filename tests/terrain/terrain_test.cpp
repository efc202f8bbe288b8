// Terrain reading: bilinear heights against analytic surfaces (a plane, exact; a paraboloid,
// whose bilinear error is known in closed form), CRS handling against GeographicLib's own UTM,
// the ESRI ASCII grid as well as GeoTIFF, tiles across a seam, and every refusal naming the file.
#include "terrain/terrain.hpp"

#include <gtest/gtest.h>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/errors.hpp"
#include "terrain/test_rasters.hpp"

namespace optiline::terrain {
namespace {

namespace fs = std::filesystem;
using testing::GridSpec;
using testing::write_raster;

std::string out_path(const std::string& name) {
  const fs::path dir = fs::path(OPTILINE_TEST_OUT) / "terrain";
  fs::create_directories(dir);
  return (dir / name).string();
}

// 20 x 20 cells of 0.005 degrees from (lat 46.1, lon 7.0) at the top-left corner.
GridSpec geographic_grid() {
  GridSpec g;
  g.west = 7.0;
  g.north = 46.1;
  g.cell_x = g.cell_y = 0.005;
  g.cols = g.rows = 20;
  return g;
}

double plane(double lon, double lat) { return 1000 + 2000 * (lon - 7.0) - 3000 * (lat - 46.0); }

// Fraction of the way from the cell centre at or below v to the next one (v in CRS units).
double frac_between_centres(double v, double first_centre, double cell) {
  const double k = (v - first_centre) / cell;
  return k - std::floor(k);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(TerrainTest, PlaneIsExactBetweenAndOnCellCentres) {
  const GridSpec g = geographic_grid();
  const std::string path = out_path("plane.tif");
  write_raster(path, "GTiff", g, plane);
  const Terrain terrain({path});
  // Between centres, on a centre, on the first and on the last centre of the grid.
  const double lons[] = {7.0123, g.centre_x(0), g.centre_x(7), g.centre_x(19), 7.0871};
  const double lats[] = {46.0371, g.centre_y(0), g.centre_y(11), g.centre_y(19), 46.0904};
  for (double lon : lons) {
    for (double lat : lats) {
      const HeightAnswer a = terrain.height(lat, lon);
      ASSERT_EQ(a.status, HeightStatus::kHeight) << lat << " " << lon;
      EXPECT_NEAR(a.height_m, plane(lon, lat), 1e-8) << lat << " " << lon;
    }
  }
}

TEST(TerrainTest, ParaboloidHasTheBilinearErrorInClosedForm) {
  // z = A (x - x0)^2 + B (y - y0)^2 + C (x - x0) (y - y0); bilinear between centres h apart, a
  // fraction t along, overestimates A x^2 by exactly A h^2 t (1 - t) (likewise in y) and
  // reproduces the twist term C x y exactly (an interpolation on triangles would not).
  const GridSpec g = geographic_grid();
  const double A = 1e6, B = 4e5, C = 3e5, x0 = 7.05, y0 = 46.05;
  const auto bowl = [&](double x, double y) {
    return A * (x - x0) * (x - x0) + B * (y - y0) * (y - y0) + C * (x - x0) * (y - y0);
  };
  const std::string path = out_path("paraboloid.tif");
  write_raster(path, "GTiff", g, bowl);
  const Terrain terrain({path});
  for (double lon : {7.0111, 7.0333, 7.0512, 7.0789}) {
    for (double lat : {46.0222, 46.0459, 46.0691}) {
      const double t = frac_between_centres(lon, g.centre_x(0), g.cell_x);
      const double u = frac_between_centres(g.centre_y(0) - lat, 0, g.cell_y);
      const double h2 = g.cell_x * g.cell_x;
      const double expected = bowl(lon, lat) + A * h2 * t * (1 - t) + B * h2 * u * (1 - u);
      const HeightAnswer a = terrain.height(lat, lon);
      ASSERT_EQ(a.status, HeightStatus::kHeight);
      EXPECT_NEAR(a.height_m, expected, 1e-7) << lat << " " << lon;
      EXPECT_GT(a.height_m - bowl(lon, lat), 0.1);  // the error is there, not interpolated away
    }
  }
}

TEST(TerrainTest, ProjectedRasterIsQueriedAtWgs84Points) {
  // UTM zone 32N, 30 m cells; z a plane in easting and northing. GeographicLib's UTMUPS (not
  // PROJ) gives the WGS84 points their UTM coordinates.
  GridSpec g;
  g.west = 400000;
  g.north = 5100000;
  g.cell_x = g.cell_y = 30;
  g.cols = g.rows = 40;
  g.epsg = 32632;
  const auto utm_plane = [](double e, double n) {
    return 500 + 0.1 * (e - 400000) + 0.05 * (5100000 - n);
  };
  const std::string path = out_path("utm32.tif");
  write_raster(path, "GTiff", g, utm_plane);
  const Terrain terrain({path});
  for (double e : {400031.0, 400377.7, 401100.2}) {
    for (double n : {5098870.5, 5099500.0, 5099969.0}) {
      double lat = 0, lon = 0;
      GeographicLib::UTMUPS::Reverse(32, true, e, n, lat, lon);
      const HeightAnswer a = terrain.height(lat, lon);
      ASSERT_EQ(a.status, HeightStatus::kHeight) << e << " " << n;
      EXPECT_NEAR(a.height_m, utm_plane(e, n), 1e-4) << e << " " << n;  // 1 mm of position
    }
  }
}

TEST(TerrainTest, EsriAsciiGridIsReadLikeGeoTiff) {
  const GridSpec g = geographic_grid();
  const std::string path = out_path("plane.asc");
  write_raster(path, "AAIGrid", g, plane);
  std::ifstream in(path);
  std::string first;
  in >> first;
  ASSERT_EQ(first, "ncols");  // really the ASCII grid, CRS in plane.prj beside it
  const Terrain terrain({path});
  for (double lon : {7.0123, 7.0555, 7.0871}) {
    for (double lat : {46.0371, 46.0904}) {
      const HeightAnswer a = terrain.height(lat, lon);
      ASSERT_EQ(a.status, HeightStatus::kHeight);
      EXPECT_NEAR(a.height_m, plane(lon, lat), 1e-6);
    }
  }
}

TEST(TerrainTest, LocalFrameQueryMatchesTheGeodesicPoint) {
  const GridSpec g = geographic_grid();
  const std::string path = out_path("plane_local.tif");
  write_raster(path, "GTiff", g, plane);
  const Terrain terrain({path});
  const core::LocalProjection frame(46.05, 7.05, core::ProjectionEarth::kWgs84);
  const double x_km = 1.2, y_km = -0.7;  // east, north
  double lat = 0, lon = 0;
  GeographicLib::Geodesic::WGS84().Direct(46.05, 7.05,
                                          std::atan2(x_km, y_km) * 180 / std::numbers::pi,
                                          std::hypot(x_km, y_km) * 1000, lat, lon);
  const HeightAnswer a = terrain.height(frame, x_km, y_km);
  ASSERT_EQ(a.status, HeightStatus::kHeight);
  EXPECT_NEAR(a.height_m, plane(lon, lat), 1e-6);
}

TEST(TerrainTest, NoDataIsRefusedWithThePlaceNamed) {
  GridSpec g = geographic_grid();
  g.nodata = -9999;
  const std::string path = out_path("hole.tif");
  write_raster(path, "GTiff", g, plane, {{5, 7}});
  const Terrain terrain({path});
  // On the hole's centre and between it and its neighbour: no data; two cells away: a height.
  EXPECT_EQ(terrain.height(g.centre_y(7), g.centre_x(5)).status, HeightStatus::kNoData);
  const double lat_between = 0.5 * (g.centre_y(7) + g.centre_y(8));
  EXPECT_EQ(terrain.height(lat_between, g.centre_x(5) + 0.001).status, HeightStatus::kNoData);
  const HeightAnswer away = terrain.height(g.centre_y(10), g.centre_x(5));
  ASSERT_EQ(away.status, HeightStatus::kHeight);
  EXPECT_NEAR(away.height_m, plane(g.centre_x(5), g.centre_y(10)), 1e-8);
  const std::string msg =
      message_of([&] { terrain.require_height_m(lat_between, g.centre_x(5), "gate 3"); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("gate 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no-data"), std::string::npos) << msg;
}

TEST(TerrainTest, OutsideTheRasterIsRefused) {
  const GridSpec g = geographic_grid();
  const std::string path = out_path("outside.tif");
  write_raster(path, "GTiff", g, plane);
  const Terrain terrain({path});
  // Heights are known between the outermost cell centres: just inside answers, just past does not.
  EXPECT_EQ(terrain.height(46.05, g.centre_x(19) - 1e-6).status, HeightStatus::kHeight);
  EXPECT_EQ(terrain.height(46.05, g.centre_x(19) + 1e-6).status, HeightStatus::kOutside);
  EXPECT_EQ(terrain.height(46.05, 7.2).status, HeightStatus::kOutside);
  EXPECT_EQ(terrain.height(g.centre_y(0) + 1e-6, 7.05).status, HeightStatus::kOutside);
  const std::string msg = message_of([&] { terrain.require_height_m(45.0, 7.05, "the start"); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("the start"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside the terrain"), std::string::npos) << msg;
}

TEST(TerrainTest, RasterWithoutCrsIsRefused) {
  GridSpec g = geographic_grid();
  g.epsg = 0;
  const std::string path = out_path("no_crs.tif");
  write_raster(path, "GTiff", g, plane);
  const std::string msg = message_of([&] { Terrain{{path}}; });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("has no coordinate reference system"), std::string::npos) << msg;
}

TEST(TerrainTest, UnreadableFilesAreRefusedNamingTheFile) {
  const std::string junk = out_path("junk.tif");
  std::ofstream(junk) << "this is not a raster\n";
  const std::string missing = out_path("missing.tif");
  fs::remove(missing);
  for (const std::string& path : {junk, missing}) {
    const std::string msg = message_of([&] { Terrain{{path}}; });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("not a raster GDAL can read"), std::string::npos) << msg;
  }
}

TEST(TerrainTest, TilesCutFromOneGridAnswerAcrossTheSeam) {
  // One 20-column grid cut into a west and an east tile of 10 columns: between the west tile's
  // last centre and the east tile's first, bilinear takes two cells from each.
  GridSpec west = geographic_grid();
  west.cols = 10;
  GridSpec east = west;
  east.west = west.west + 10 * west.cell_x;
  const std::string wpath = out_path("tile_w.tif"), epath = out_path("tile_e.tif");
  write_raster(wpath, "GTiff", west, plane);
  write_raster(epath, "GTiff", east, plane);
  const double seam = east.west;
  const double lons[] = {seam - 0.0024, seam - 1e-7, seam, seam + 0.0013, seam + 0.0049};
  for (const auto& order : {std::vector{wpath, epath}, std::vector{epath, wpath}}) {
    const Terrain terrain(order);
    for (double lon : lons) {
      const HeightAnswer a = terrain.height(46.0437, lon);
      ASSERT_EQ(a.status, HeightStatus::kHeight) << lon;
      EXPECT_NEAR(a.height_m, plane(lon, 46.0437), 1e-8) << lon;
    }
  }
  // Either tile alone does not reach across.
  EXPECT_EQ(Terrain({wpath}).height(46.0437, seam - 0.001).status, HeightStatus::kOutside);
  EXPECT_EQ(Terrain({epath}).height(46.0437, seam + 0.001).status, HeightStatus::kOutside);
}

}  // namespace
}  // namespace optiline::terrain
