// Flight detection on sparse tracks (src/xc/README.md §Flight detection): a track thinned to every
// 10th or 20th fix (as ../shared/peers/igc-xc-score/decimate.js thins it) gives the same flights as
// the original, each take-off and landing within a few thinned intervals, and keeps its score
// within what the thinning removes; on our fixtures and all 33 peer flights. Before the thresholds
// scaled with the fix interval, AshleyS-2022-07-16 at every 20th fix split into 4 flights,
// lunch-break lost its second flight as a car ride and discontinuity and d3p at every 10th fix
// gained a false landing; before take-off counted the time each moving fix holds, hiking-up at
// every 20th fix took off 19 min late.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "geo/earth.hpp"
#include "xc/flight_detect.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

namespace fs = std::filesystem;

/** decimate.js IN OUT K: keeps every non-B line and every K-th valid B record with a new
 *  timestamp (the peer's script, line for line). */
std::string decimate(const std::string& text, int k) {
  static const std::regex b(R"(^B(\d{6})\d{7}[NS]\d{8}[EW]([AV]))");
  std::istringstream in(text);
  std::string line, out, prev;
  long idx = 0;
  while (std::getline(in, line)) {
    std::string t = line;
    while (!t.empty() && (t.back() == '\r' || t.back() == ' ')) t.pop_back();
    const auto first = t.find_first_not_of(" \t");
    if (first == std::string::npos || t[first] != 'B') {
      out += line + "\n";
      continue;
    }
    std::smatch m;
    const std::string tt = t.substr(first);
    if (!std::regex_search(tt, m, b) || m[2] != "A" || m[1] == prev) continue;
    prev = m[1];
    if (idx++ % k == 0) out += line + "\n";
  }
  return out;
}

double median_interval_s(const IgcFile& f) {
  std::vector<std::int64_t> dt;
  for (std::size_t i = 1; i < f.fixes.size(); ++i)
    dt.push_back(f.fixes[i].t_s - f.fixes[i - 1].t_s);
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return static_cast<double>(dt[dt.size() / 2]);
}

void expect_same_flights(const std::string& text, const std::string& name) {
  const IgcFile full = parse_igc(text, name);
  const FlightDetection full_flights = detect_flights(full);
  const double interval = median_interval_s(full);
  for (int k : {10, 20}) {
    const IgcFile thin = parse_igc(decimate(text, k), name + " every " + std::to_string(k));
    const FlightDetection thin_flights = detect_flights(thin);
    ASSERT_EQ(thin_flights.flights.size(), full_flights.flights.size())
        << name << " every " << k << "th fix";
    EXPECT_EQ(thin_flights.default_flight, full_flights.default_flight) << name << " k=" << k;
    // Within 5 thinned intervals (the thinned track cannot place them closer than one). A
    // landing may come later where the original track is on the ground in between: every fix
    // from its landing to the thinned one within 300 m of its landing (the pilot walking about
    // the landing field: dup-fixes.igc at every 10th fix lands 194 s late, 167 m away, because
    // a 7 m GNSS altitude step cuts its first still run at 50 s of the 60 s a landing needs).
    const double slack = 5 * k * interval;
    for (std::size_t i = 0; i < full_flights.flights.size(); ++i) {
      const auto& a = full_flights.flights[i];
      const auto& b = thin_flights.flights[i];
      const std::string what =
          name + " k=" + std::to_string(k) + " flight " + std::to_string(i + 1);
      EXPECT_NEAR(thin.fixes[b.first].t_s, full.fixes[a.first].t_s, slack) << what << " take-off";
      const std::int64_t landed = full.fixes[a.last].t_s, thin_landed = thin.fixes[b.last].t_s;
      if (thin_landed <= landed + slack) {
        EXPECT_NEAR(thin_landed, landed, slack) << what << " landing";
        continue;
      }
      double walked_m = 0;
      for (std::size_t j = a.last; j < full.fixes.size() && full.fixes[j].t_s <= thin_landed; ++j) {
        walked_m = std::max(
            walked_m,
            1000 * geo::sphere_distance_km({full.fixes[a.last].lat_deg, full.fixes[a.last].lon_deg},
                                           {full.fixes[j].lat_deg, full.fixes[j].lon_deg}));
      }
      EXPECT_LE(walked_m, 300) << what << " landing " << thin_landed - landed
                               << " s late, not on the ground in between";
    }
  }
}

std::string read(const fs::path& p) { return core::read_file(p, 64u << 20); }

TEST(Decimation, OurFixturesKeepTheirFlights) {
  const fs::path dir = fs::path(OPTILINE_SOURCE_DIR);
  for (const char* f :
       {"tests/xc_input/two-flights.igc", "tests/xc_input/top-landing.igc",
        "tests/xc_input/hike-and-fly.igc", "tests/xc_input/signal-loss.igc",
        "examples/sim-fai-triangle-seed7.igc", "examples/sim-free-distance-seed5.igc"}) {
    expect_same_flights(read(dir / f), f);
  }
}

/** `text` thinned to every 10th and 20th fix scores (XContest) a subset of the fixes: never
 *  more than the whole track, and at least `min_share` of it (only the detail thinning removes);
 *  with `same_type` the best type stays too. */
void expect_thinned_scores(const std::string& text, double min_share, bool same_type) {
  const RuleSet rules = load_rules("xcontest");
  const model::XcScore full = score_flight(parse_igc(text, "full"), rules);
  for (int k : {10, 20}) {
    const model::XcScore thin = score_flight(parse_igc(decimate(text, k), "thin"), rules);
    EXPECT_LE(thin.best.score, full.best.score + 1e-9) << k;
    EXPECT_GE(thin.best.score, min_share * full.best.score) << k;
    if (same_type) {
      EXPECT_EQ(thin.best.type, full.best.type) << k;
    }
  }
}

TEST(Decimation, ThinnedExampleKeepsItsScore) {
  expect_thinned_scores(read(fs::path(OPTILINE_SOURCE_DIR) / "examples/sim-fai-triangle-seed7.igc"),
                        0.95, true);
}

// hiking-up.igc thinned keeps its score within what thinning removes (each turnpoint can move by
// half a thinned interval of flight): at every 20th fix 37.97 of 38.43 (1.2% less); when its
// take-off came 19 min late it scored 36.19 (5.8% less), outside the 3% allowed here.
TEST(Decimation, ThinnedPeerFlightKeepsItsScore) {
  const fs::path file =
      fs::path(OPTILINE_SHARED_DIR) / "peers" / "igc-xc-score" / "flights" / "hiking-up.igc";
  if (!fs::exists(file)) GTEST_SKIP() << "peer flights absent: " << file;
  expect_thinned_scores(read(file), 0.97, false);
}

TEST(Decimation, PeerFlightsKeepTheirFlights) {
  const fs::path dir = fs::path(OPTILINE_SHARED_DIR) / "peers" / "igc-xc-score" / "flights";
  if (!fs::exists(dir)) GTEST_SKIP() << "peer flights absent: " << dir;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".igc") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 33u) << dir;
  for (const fs::path& f : files) expect_same_flights(read(f), f.filename().string());
}

}  // namespace
}  // namespace optiline::xc
