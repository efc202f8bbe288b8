// Terrain benchmark (issue 27 target: reading a 10 km x 10 km 30 m tile under 0.2 s). Writes two
// such GeoTIFFs with GDAL (UTM 32N at 30 m, like a national lidar DEM resampled; WGS84 at 1 arc
// second, like SRTM or Copernicus GLO-30), then times opening + reading each (a Terrain made of
// it) and a million bilinear height queries at WGS84 points. Prints figures, never a test.
//
// usage: bench_terrain [OUT_DIR]   (default /tmp/optiline_terrain_bench)
#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "terrain/terrain.hpp"
#include "tests/bench/bench_clock.hpp"
#include "tests/terrain/test_rasters.hpp"

namespace {

using optiline::terrain::HeightStatus;
using optiline::terrain::Terrain;
using optiline::terrain::testing::GridSpec;

// Smooth hills: a few hundred metres of relief over the tile.
double hills(double x, double y, double scale) {
  return 1500 + 300 * std::sin(x / (1500 * scale)) * std::cos(y / (2100 * scale));
}

constexpr int kQueries = 1000000;
constexpr int kOpenRepeats = 5;

void bench(const char* name, const std::string& path, double lat0, double lat1, double lon0,
           double lon1) {
  double first_open_s = 0, best_open_s = 1e9;
  for (int i = 0; i < kOpenRepeats; ++i) {
    const double t0 = optiline::bench::wall_s();
    const Terrain terrain({path});
    const double dt = optiline::bench::wall_s() - t0;
    if (i == 0) first_open_s = dt;
    best_open_s = std::min(best_open_s, dt);
  }
  const Terrain terrain({path});
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> lat(lat0, lat1), lon(lon0, lon1);
  std::vector<double> lats(kQueries), lons(kQueries);
  for (int i = 0; i < kQueries; ++i) lats[i] = lat(rng), lons[i] = lon(rng);
  double sum_m = 0;
  int answered = 0;
  const double c0 = optiline::bench::thread_cpu_s(), t0 = optiline::bench::wall_s();
  for (int i = 0; i < kQueries; ++i) {
    const auto a = terrain.height(lats[i], lons[i]);
    if (a.status == HeightStatus::kHeight) sum_m += a.height_m, ++answered;
  }
  const double wall = optiline::bench::wall_s() - t0, cpu = optiline::bench::thread_cpu_s() - c0;
  const auto& tile = terrain.tiles().front();
  std::printf(
      "%-10s %zux%zu cells  open+read: first %.4f s, best of %d %.4f s  |  %d queries: %.3f s "
      "wall, %.3f s cpu (%.0f ns each), %d answered, mean %.2f m\n",
      name, tile.cols(), tile.rows(), first_open_s, kOpenRepeats, best_open_s, kQueries, wall, cpu,
      1e9 * cpu / kQueries, answered, answered ? sum_m / answered : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path("/tmp/optiline_terrain_bench");
  fs::create_directories(dir);

  GridSpec utm;  // 334 x 334 cells of 30 m: 10.02 km square
  utm.west = 400000;
  utm.north = 5110000;
  utm.cell_x = utm.cell_y = 30;
  utm.cols = utm.rows = 334;
  utm.epsg = 32632;
  const std::string utm_path = (dir / "utm32_30m.tif").string();
  optiline::terrain::testing::write_raster(utm_path, "GTiff", utm,
                                           [](double e, double n) { return hills(e, n, 1); });

  GridSpec geo;  // 1 arc second cells over 0.09 x 0.13 degrees at 46 N: about 10 km square
  geo.west = 7.0;
  geo.north = 46.09;
  geo.cell_x = geo.cell_y = 1.0 / 3600;
  geo.cols = 468;
  geo.rows = 324;
  const std::string geo_path = (dir / "wgs84_1arcsec.tif").string();
  optiline::terrain::testing::write_raster(geo_path, "GTiff", geo, [](double lon, double lat) {
    return hills(lon * 77000, lat * 111000, 1);
  });

  // Query points well inside each tile (WGS84 boxes inside the UTM square).
  double lat_s = 0, lon_w = 0, lat_n = 0, lon_e = 0;
  GeographicLib::UTMUPS::Reverse(32, true, 401000, 5101000, lat_s, lon_w);
  GeographicLib::UTMUPS::Reverse(32, true, 409000, 5109000, lat_n, lon_e);
  bench("utm32-30m", utm_path, lat_s, lat_n, lon_w, lon_e);
  bench("wgs84-1as", geo_path, 46.005, 46.085, 7.005, 7.125);
  return 0;
}
