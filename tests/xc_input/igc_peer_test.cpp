/** Parses the peer igc-xc-score's public test flights (../shared/peers/igc-xc-score, skipped when
 *  absent): every file parses, fix counts agree with an independent count of valid B records,
 *  and the flight the peer trims (expected.json launch_landing, indices into its filtered fixes:
 *  A-valid, consecutive duplicate times removed) matches our detected flights. */
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "xc/flight.hpp"
#include "xc/flight_detect.hpp"
#include "xc/igc_parser.hpp"

namespace fs = std::filesystem;
using optiline::xc::IgcFile;

namespace {

const fs::path kPeer = fs::path(OPTILINE_SHARED_DIR) / "peers" / "igc-xc-score";

struct PeerFix {
  std::int64_t line = 0;
  int t_s = 0;
};

/** The peer's filtered fixes, rebuilt independently of our parser: valid (A) B records with a
 *  time different from the previous one. */
std::vector<PeerFix> peer_filtered(const std::string& text) {
  std::vector<PeerFix> out;
  std::istringstream in(text);
  std::string line;
  std::int64_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.size() < 35 || line[0] != 'B' || line[24] != 'A') continue;
    const int t = std::stoi(line.substr(1, 2)) * 3600 + std::stoi(line.substr(3, 2)) * 60 +
                  std::stoi(line.substr(5, 2));
    if (!out.empty() && out.back().t_s == t) continue;
    out.push_back({n, t});
  }
  return out;
}

/** Time overlap of two [a, b] intervals over their union. */
double iou(double a0, double a1, double b0, double b1) {
  const double inter = std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  const double uni = std::max(a1, b1) - std::min(a0, b0);
  return uni <= 0 ? 1.0 : inter / uni;
}

}  // namespace

TEST(IgcPeerFlights, EveryFileParsesWithoutWarnings) {
  if (!fs::exists(kPeer / "flights")) GTEST_SKIP() << "no peer data at " << kPeer;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kPeer / "flights")) {
    if (e.path().extension() == ".igc") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 33u);
  std::size_t bytes = 0, fixes = 0;
  double parse_ms = 0;
  for (const auto& p : files) {
    SCOPED_TRACE(p.filename().string());
    const std::string text = optiline::core::read_file(p, optiline::xc::kMaxIgcBytes);
    const auto t0 = std::chrono::steady_clock::now();
    const IgcFile igc = optiline::xc::parse_igc(text, p.string());
    parse_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    bytes += text.size();
    fixes += igc.fixes.size();
    EXPECT_GE(igc.fixes.size(), 200u);
    EXPECT_FALSE(igc.date.empty());
    // The one warning in the peer's files is the altitude outlier of 465.33 (src/xc/README.md
    // §Altitude outliers), tested below; every other file is free of outliers (no false positives
    // at 1 s to 20 s).
    const bool outlier_file = p.filename() == "freeflight-xcontest-465.33.igc";
    for (const auto& d : igc.diagnostics) {
      if (outlier_file && d.line == 36575) continue;
      EXPECT_NE(d.severity, optiline::model::XcSeverity::kWarning) << d.line << ": " << d.message;
    }
  }
  // A figure, not an assertion (speed is measured in tests/bench, never asserted).
  std::printf("parsed %zu files, %.1f MB, %zu fixes in %.0f ms (%.0f MB/s), detection included\n",
              files.size(), static_cast<double>(bytes) / 1e6, fixes, parse_ms,
              static_cast<double>(bytes) / 1e3 / std::max(parse_ms, 1e-3));
}

TEST(IgcPeerFlights, ParseAndMatchPeerTrim) {
  if (!fs::exists(kPeer / "expected.json")) GTEST_SKIP() << "no peer data at " << kPeer;
  std::ifstream in(kPeer / "expected.json");
  const auto expected = nlohmann::json::parse(in);
  std::map<std::string, nlohmann::json> by_file;  // first entry per file
  for (const auto& e : expected) by_file.emplace(e.at("file").get<std::string>(), e);
  ASSERT_GE(by_file.size(), 30u);
  for (const auto& [name, e] : by_file) {
    SCOPED_TRACE(name);
    const fs::path file = kPeer / "flights" / name;
    const std::string text = optiline::core::read_file(file, optiline::xc::kMaxIgcBytes);
    const IgcFile igc = optiline::xc::parse_igc(text, file.string());
    const auto peer = peer_filtered(text);
    ASSERT_EQ(static_cast<std::int64_t>(peer.size()), e.at("filtered").get<std::int64_t>());
    // Ours drops what the peer drops plus backward times, 0/0 positions and spikes, none of which
    // these files have: the same fixes.
    EXPECT_EQ(igc.fixes.size(), peer.size());
    EXPECT_TRUE(igc.spikes.empty());
    EXPECT_EQ(igc.b_records, e.at("fixes").get<std::int64_t>());
    const optiline::xc::FlightDetection detected = optiline::xc::detect_flights(igc);
    ASSERT_FALSE(detected.flights.empty());
    ASSERT_LT(detected.default_flight, detected.flights.size());
    for (std::size_t k = 1; k < igc.fixes.size(); ++k)
      ASSERT_LT(igc.fixes[k - 1].t_s, igc.fixes[k].t_s);

    if (!e.at("trim").get<bool>()) continue;
    const auto& ll = e.at("launch_landing");
    // The peer scores every trimmed flight and keeps the best: find the one holding its answer.
    std::size_t peer_pick = 0;
    const auto& tps = e.at("turnpoints");
    if (ll.size() > 1 && !tps.empty()) {
      const double lat = tps[0][0].get<double>(), lon = tps[0][1].get<double>();
      auto hit = std::find_if(igc.fixes.begin(), igc.fixes.end(), [&](const auto& f) {
        return std::abs(f.lat_deg - lat) < 1e-7 && std::abs(f.lon_deg - lon) < 1e-7;
      });
      ASSERT_NE(hit, igc.fixes.end());
      for (std::size_t k = 0; k < ll.size(); ++k) {
        const auto a = peer[ll[k][0].get<std::size_t>()].t_s,
                   b = peer[ll[k][1].get<std::size_t>()].t_s;
        if (hit->t_s >= a && hit->t_s <= b) peer_pick = k;
      }
    }
    const auto& seg = detected.flights[detected.default_flight];
    const double our0 = static_cast<double>(igc.fixes[seg.first].t_s);
    const double our1 = static_cast<double>(igc.fixes[seg.last].t_s);
    const double p0 = peer[ll[peer_pick][0].get<std::size_t>()].t_s;
    const double p1 = peer[ll[peer_pick][1].get<std::size_t>()].t_s;
    std::printf("%-34s peer %zu flight(s) [%6.0f, %6.0f]  ours %zu [%6.0f, %6.0f]  overlap %.3f\n",
                name.c_str(), ll.size(), p0, p1, detected.flights.size(), our0, our1,
                iou(our0, our1, p0, p1));
    EXPECT_GE(iou(our0, our1, p0, p1), 0.95);
    EXPECT_EQ(detected.flights.size(), ll.size());
  }
}

namespace {

/** GNSS altitude of the B record on each line, read from the text independently of the parser
 *  (line number -> m); only A fixes. */
std::map<std::int64_t, int> gnss_altitudes(const std::string& text) {
  std::map<std::int64_t, int> out;
  std::istringstream in(text);
  std::string line;
  std::int64_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.size() >= 35 && line[0] == 'B' && line[24] == 'A') {
      out[n] = std::stoi(line.substr(30, 5));
    }
  }
  return out;
}

}  // namespace

TEST(IgcPeerFlights, AltitudeOutlierOf465IsDiagnosedAndLeftOutOfTheAltitudes) {
  const fs::path file = kPeer / "flights" / "freeflight-xcontest-465.33.igc";
  if (!fs::exists(file)) GTEST_SKIP() << "no peer data at " << kPeer;
  const std::string text = optiline::core::read_file(file, optiline::xc::kMaxIgcBytes);
  const IgcFile igc = optiline::xc::parse_igc(text, file.string());
  // The two fixes at 5462 and 5456 m between 2700 and 2804 m (src/xc/README.md §Altitude outliers,
  // issue 12).
  std::vector<std::int64_t> flagged;
  for (const auto& f : igc.fixes) {
    if (f.gnss_alt_outlier) flagged.push_back(f.igc_line);
    EXPECT_FALSE(f.pressure_alt_outlier);  // the file has no pressure altitude
  }
  EXPECT_EQ(flagged, (std::vector<std::int64_t>{36575, 36576}));
  std::size_t diagnosed = 0;
  for (const auto& d : igc.diagnostics) {
    if (d.message.find("altitude outlier") == std::string::npos) continue;
    ++diagnosed;
    EXPECT_EQ(d.line, 36575);
    EXPECT_NE(d.message.find("lines 36575-36576"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("5462 m"), std::string::npos) << d.message;
  }
  EXPECT_EQ(diagnosed, 1u);
  // The maximum altitude is the file's highest good fix, found from the text alone.
  const auto raw = gnss_altitudes(text);
  int raw_max = 0, good_max = 0;
  for (const auto& [line, alt] : raw) {
    raw_max = std::max(raw_max, alt);
    if (line != 36575 && line != 36576) good_max = std::max(good_max, alt);
  }
  ASSERT_EQ(raw_max, 5462);
  double max_alt = -1e9;
  for (const auto& f : igc.fixes) max_alt = std::max(max_alt, f.gnss_alt_m);
  EXPECT_DOUBLE_EQ(max_alt, good_max);
  EXPECT_LT(good_max, 3000);
  // Interpolated in time between 2700 m (19:45:22) and 2804 m (19:45:25).
  for (const auto& f : igc.fixes) {
    if (f.igc_line == 36575) {
      EXPECT_NEAR(f.gnss_alt_m, 2700 + 104.0 / 3, 1e-9);
    } else if (f.igc_line == 36576) {
      EXPECT_NEAR(f.gnss_alt_m, 2700 + 208.0 / 3, 1e-9);
    }
  }
}
