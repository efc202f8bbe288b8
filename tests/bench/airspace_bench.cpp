// bench_airspace: the airspace check's cost beyond the scoring (src/xc/AIRSPACE.md), for a
// 40 000-fix track against a national OpenAir file written by tests/bench/gen_openair.py:
//   python3 tests/bench/gen_openair.py -o /tmp/national.txt
//   build/bench/bench_airspace /tmp/national.txt [fixes] [repeats]
// The track is a seeded persistent random walk at 12 m/s with a fix a second (a long cross-
// country flight's shape: about 480 km of path over a few hundred km), in the file's middle.
// Prints the median and the fastest of the repeats for reading + parsing the file and for the
// check; the target is read + check under 50 ms.
#include <GeographicLib/Geodesic.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "xc/airspace_check.hpp"

namespace {

optiline::model::XcTrack walk(std::size_t n) {
  std::mt19937 rng(42);
  std::normal_distribution<double> turn(0, 3), climb(0, 1.5);
  optiline::model::XcTrack t;
  double lat = 46.0, lon = 3.0, heading = 60, alt = 1500;
  for (std::size_t i = 0; i < n; ++i) {
    heading += turn(rng);
    double a2 = 0;
    GeographicLib::Geodesic::WGS84().Direct(lat, lon, heading, 12, lat, lon, a2);
    alt = std::clamp(alt + climb(rng), 300.0, 4000.0);
    t.lat.push_back(lat);
    t.lon.push_back(lon);
    t.alt_m.push_back(alt);
    t.pressure_alt_m.push_back(alt - 30);
    t.t_s.push_back(36000 + static_cast<std::int64_t>(i));
  }
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_airspace OPENAIR_FILE [fixes=40000] [repeats=15]\n");
    return 2;
  }
  const std::string file = argv[1];
  const std::size_t fixes = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 40000;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 15;
  const optiline::model::XcTrack track = walk(fixes);
  std::vector<double> read_ms, check_ms;
  optiline::model::XcAirspaceCheck last;
  std::size_t airspaces = 0;
  for (int r = 0; r < repeats; ++r) {
    using optiline::bench::wall_s;
    const double t0 = wall_s();
    const optiline::xc::AirspaceSet set = optiline::xc::read_airspace_files({file});
    const double t1 = wall_s();
    std::vector<optiline::model::XcDiagnostic> diags;
    last = optiline::xc::check_airspace(set, track, "2022-07-16", {}, diags);
    const double t2 = wall_s();
    read_ms.push_back((t1 - t0) * 1e3);
    check_ms.push_back((t2 - t1) * 1e3);
    airspaces = set.airspaces.size();
  }
  std::vector<double> total(read_ms.size());
  for (std::size_t i = 0; i < total.size(); ++i) total[i] = read_ms[i] + check_ms[i];
  std::printf("airspaces %zu, fixes %zu, repeats %d\n", airspaces, fixes, repeats);
  std::printf("near the track %zu, violated %zu, skipped (AGL) %zu\n", last.shapes.size(),
              last.violations.size(), last.skipped.size());
  std::printf("read+parse ms: median %.2f, min %.2f\n", median(read_ms),
              *std::min_element(read_ms.begin(), read_ms.end()));
  std::printf("check ms:      median %.2f, min %.2f\n", median(check_ms),
              *std::min_element(check_ms.begin(), check_ms.end()));
  std::printf("total ms:      median %.2f, min %.2f (target < 50)\n", median(total),
              *std::min_element(total.begin(), total.end()));
  return 0;
}
