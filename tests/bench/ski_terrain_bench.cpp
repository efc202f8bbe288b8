// Ski courses on terrain (src/ski/README.md §Terrain): a course's default serial solve on the
// plane and on a terrain course of the same geometry (the same mesh), a plane raster (the same
// answer), a rolling one and a bumpy one (most segments timed on sub-chords), and what reading
// and sampling the raster costs. Target (issue 27): the terrain course's solve within 1.5x the
// plane course's (the plane and rolling rasters; the bumpy one is printed beside them).
//
//   build/bench/bench_ski_terrain [COURSE]   (default embedded:gs-symmetric.json)
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "ski/surface.hpp"
#include "tests/bench/bench_clock.hpp"
#include "tests/terrain/test_rasters.hpp"

namespace {

using namespace optiline;
constexpr double kDeg = M_PI / 180;
constexpr double kLat0 = 46.0, kLon0 = 7.0, kBearing = 0;

/** A WGS84 raster of 1 m cells around the start, heights 1500 + h(x, d) (course x, horizontal d;
 *  bearing 0: x east, d north). */
std::string write_hill(const std::string& path, double length_m, double half_width_m,
                       const std::function<double(double, double)>& h) {
  const GeographicLib::LocalCartesian enu(kLat0, kLon0, 0);
  terrain::testing::GridSpec g;
  g.cell_y = 1 / 111132.0;
  g.cell_x = 1 / (111320.0 * std::cos(kLat0 * kDeg));
  g.west = kLon0 - (half_width_m + 10) * g.cell_x;
  g.north = kLat0 + 10 * g.cell_y;
  g.cols = static_cast<int>(2 * half_width_m + 20);
  g.rows = static_cast<int>(length_m + 20);
  terrain::testing::write_raster(path, "GTiff", g, [&](double lon, double lat) {
    double e = 0, n = 0, u = 0;
    enu.Forward(lat, lon, 0, e, n, u);
    return 1500 + h(e, -n);
  });
  return path;
}

/** The plane course's geometry as a terrain course on `raster` (y scaled to horizontal). */
ski::Course on_terrain(ski::Course c, const std::string& raster) {
  const double ca = std::cos(c.slope_deg * kDeg);
  c.start_y_m *= ca;
  for (ski::Gate& g : c.gates) g.y_m *= ca;
  c.finish_y_m *= ca;
  c.geo = ski::GeoFrame{};
  c.geo->lat_deg = kLat0;
  c.geo->lon_deg = kLon0;
  c.geo->bearing_deg = 180;  // fall line south: d = -n, x = -e (the raster's h(e, -n) mirrors x)
  c.terrain = ski::TerrainSource{raster, 1};
  c.surface = ski::sample_terrain(c, raster, 1);
  c.slope_deg = c.surface->mean_slope_deg(c.start_x_m, c.start_y_m, c.finish_y_m);
  return c;
}

double solve_s(const ski::Course& c, double& time_s) {
  ski::SolveOptions o;
  o.backend = model::Backend::kSerial;
  o.progress = false;
  const double t0 = bench::thread_cpu_s();
  const model::SkiResult r = ski::solve_course(c, o);
  const double cpu = bench::thread_cpu_s() - t0;
  time_s = r.time_s.value_or(NAN);
  return cpu;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "embedded:gs-symmetric.json";
  const ski::Course plane = ski::load_course(name);
  const double ta = std::tan(plane.slope_deg * kDeg);
  const double length = plane.finish_y_m + 10,
               half = std::max(-plane.corridor_x_min_m, plane.corridor_x_max_m) + 5;
  const auto dir = std::filesystem::temp_directory_path() / "optiline_bench_ski_terrain";
  std::filesystem::create_directories(dir);
  const std::string flat = write_hill((dir / "plane.tif").string(), length, half,
                                      [&](double, double d) { return -ta * d; });
  // Rolling: the same mean grade, +-3 deg over a 40 m wave down and a cross-slope of 2 deg.
  const std::string rolling =
      write_hill((dir / "rolling.tif").string(), length, half, [&](double e, double d) {
        return -ta * d - 40 / (2 * M_PI) * std::tan(3 * kDeg) * std::cos(2 * M_PI * d / 40) +
               std::tan(2 * kDeg) * e;
      });
  // Bumpy: waves 1 m high and 25 m long down the fall line, whose chords depart from the ground
  // by up to 1.6 cm even on 2 m rows: most segments are timed on sub-chords (the costly case).
  const std::string bumpy =
      write_hill((dir / "bumpy.tif").string(), length, half,
                 [&](double, double d) { return -ta * d - 0.5 * std::cos(2 * M_PI * d / 25); });
  const double r0 = bench::wall_s();
  const ski::Course on_plane = on_terrain(plane, flat);
  const double read_s = bench::wall_s() - r0;
  const ski::Course on_rolling = on_terrain(plane, rolling);
  const ski::Course on_bumpy = on_terrain(plane, bumpy);
  double t_plane = 0, t_flat = 0, t_roll = 0, t_bump = 0;
  const double c_plane = solve_s(plane, t_plane);
  const double c_flat = solve_s(on_plane, t_flat);
  const double c_roll = solve_s(on_rolling, t_roll);
  const double c_bump = solve_s(on_bumpy, t_bump);
  std::printf("course %s, default serial solve (CPU s of this thread)\n", name.c_str());
  std::printf("  read + sample the raster: %.3f s wall (%d x %d grid nodes)\n", read_s,
              on_plane.surface->cols(), on_plane.surface->rows());
  std::printf("  plane course          %7.3f s CPU  line %.6f s\n", c_plane, t_plane);
  std::printf("  plane raster          %7.3f s CPU  line %.6f s  (%.2fx, time ratio %.2e)\n",
              c_flat, t_flat, c_flat / c_plane, t_flat / t_plane - 1);
  std::printf("  rolling raster        %7.3f s CPU  line %.6f s  (%.2fx)\n", c_roll, t_roll,
              c_roll / c_plane);
  std::printf("  bumpy raster          %7.3f s CPU  line %.6f s  (%.2fx, mostly sub-chords)\n",
              c_bump, t_bump, c_bump / c_plane);
  std::printf("  target: terrain within 1.5x of the plane: %s\n",
              c_flat <= 1.5 * c_plane && c_roll <= 1.5 * c_plane ? "met" : "NOT met");
  std::filesystem::remove_all(dir);
  return 0;
}
