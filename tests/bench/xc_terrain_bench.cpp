// XC terrain benchmark: the cost of the ground under a scored flight (src/xc/README.md,
// "Terrain"). Scores FLIGHT.igc once (best only), writes one-degree WGS84 tiles at 3 arc seconds
// (SRTM3-like, 1201 x 1201 cells each, smooth hills) covering the track with GDAL, then times
// opening them and xc::check_score_terrain (a bilinear query per fix across the tiles) against the
// scoring time. Prints figures, never a test. The tiles stay in OUT_DIR for timing `optiline xc
// --terrain` by hand.
//
// usage: bench_xc_terrain FLIGHT.igc [REPEATS] [OUT_DIR]   (default 15, /tmp/optiline_xc_terrain)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "tests/bench/bench_clock.hpp"
#include "tests/terrain/test_rasters.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"
#include "xc/terrain_check.hpp"

namespace {

using optiline::bench::wall_s;

double hills(double lon, double lat) {
  return 1200 + 600 * std::sin(lon * 40) * std::cos(lat * 55) + 200 * std::sin(lat * 170);
}

/** One-degree tiles over the track's box, 3 arc seconds, cell centres on whole seconds. */
std::vector<std::string> write_tiles(const optiline::model::XcTrack& t, const std::string& dir) {
  const auto [lat0, lat1] = std::minmax_element(t.lat.begin(), t.lat.end());
  const auto [lon0, lon1] = std::minmax_element(t.lon.begin(), t.lon.end());
  std::vector<std::string> paths;
  for (int la = static_cast<int>(std::floor(*lat0)); la <= static_cast<int>(std::floor(*lat1));
       ++la) {
    for (int lo = static_cast<int>(std::floor(*lon0)); lo <= static_cast<int>(std::floor(*lon1));
         ++lo) {
      optiline::terrain::testing::GridSpec g;
      const double cell = 3.0 / 3600;
      g.west = lo - cell / 2, g.north = la + 1 + cell / 2, g.cell_x = cell, g.cell_y = cell;
      g.cols = 1201, g.rows = 1201;
      const std::string path = dir + "/N" + std::to_string(la) + "E" + std::to_string(lo) + ".tif";
      optiline::terrain::testing::write_raster(path, "GTiff", g, hills);
      paths.push_back(path);
    }
  }
  return paths;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_xc_terrain FLIGHT.igc [REPEATS] [OUT_DIR]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 15;
  const std::string dir = argc > 3 ? argv[3] : "/tmp/optiline_xc_terrain";
  std::filesystem::create_directories(dir);
  const auto igc = optiline::xc::parse_igc(
      optiline::core::read_file(argv[1], optiline::xc::kMaxIgcBytes), argv[1]);
  optiline::xc::ScoreOptions o;
  o.prove_all_types = false;
  double t0 = wall_s();
  optiline::model::XcScore score =
      optiline::xc::score_flight(igc, optiline::xc::load_rules("xcontest"), o);
  const double score_s = wall_s() - t0;
  const std::vector<std::string> tiles = write_tiles(score.track, dir);
  t0 = wall_s();
  const double c0 = optiline::bench::process_cpu_s();
  const optiline::terrain::Terrain terrain(tiles);
  const double open_s = wall_s() - t0, open_cpu_s = optiline::bench::process_cpu_s() - c0;
  std::vector<double> check_s;
  for (int r = 0; r < repeats; ++r) {
    optiline::model::XcScore s = score;
    t0 = wall_s();
    optiline::xc::check_score_terrain(s, &terrain);
    check_s.push_back(wall_s() - t0);
  }
  std::sort(check_s.begin(), check_s.end());
  const double fixes = static_cast<double>(score.track.lat.size());
  std::printf("flight %s: %.0f fixes, scored (best only) in %.1f ms\n", argv[1], fixes,
              score_s * 1e3);
  std::printf(
      "terrain: %zu one-degree tiles at 3\" (1201 x 1201) in %s, opened in %.1f ms (%.1f ms CPU)\n",
      tiles.size(), dir.c_str(), open_s * 1e3, open_cpu_s * 1e3);
  std::printf("ground check over %d repeats: fastest %.2f ms, median %.2f ms (%.0f ns a fix)\n",
              repeats, check_s.front() * 1e3, check_s[check_s.size() / 2] * 1e3,
              check_s[check_s.size() / 2] * 1e9 / fixes);
  std::string list;
  for (const std::string& p : tiles) list += " --terrain " + p;
  std::printf("by hand: optiline xc %s --best-only -o /dev/null%s\n", argv[1], list.c_str());
  return 0;
}
