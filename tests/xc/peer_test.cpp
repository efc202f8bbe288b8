// The peer's test flights (../shared/peers/igc-xc-score, skipped when absent): every flight of
// its expected.json scored under the listed rules, proven optimal; the peer's own solution,
// re-scored independently from its fixes, never beats ours; on `*-xcontest-NNN.NN.igc` the
// XContest score is the published NNN.NN or up to 0.02 above it; every solution re-scores
// independently (independent_scorer.hpp) to its own score. Built twice: the heavy flights
// (over kSplitFixes fixes) in xc_peer_slow_test (label slow, not run under the sanitizers).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "independent_scorer.hpp"
#include "xc/flight.hpp"
#include "xc/flight_detect.hpp"
#include "xc/scorer.hpp"
#include "xc/solver.hpp"

#ifndef OPTILINE_PEER_SLOW
#define OPTILINE_PEER_SLOW 0
#endif

namespace optiline::xc {
namespace {

constexpr std::int64_t kSplitFixes = 20000;

const std::filesystem::path kPeer =
    std::filesystem::path(OPTILINE_SHARED_DIR) / "peers/igc-xc-score";

std::string our_rules(const std::string& peer) {
  if (peer == "FFVL") return "ffvl";
  if (peer == "XContest") return "xcontest";
  if (peer == "FAI") return "fai";
  if (peer == "FAI-Cylinders") return "fai-cylinders";
  if (peer == "FAI-OAR") return "fai-oar";
  if (peer == "FAI-OAR2") return "fai-oar2";
  if (peer == "XCLeague") return "xcleague";
  return "";
}

/** The fix of the scored segment at exactly this position (the peer reports fix positions),
 *  or -1. */
std::int64_t find_fix(const IgcFile& igc, const FlightSegment& seg, const nlohmann::json& p) {
  // The peer reads positions without the LAD/LOD digits, so match the nearest fix.
  const double lat = p[0].get<double>(), lon = p[1].get<double>();
  std::int64_t best = -1;
  double best_d = 2e-5;  // LAD/LOD digits move a fix by up to 1.5e-5 degrees
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    const double d =
        std::max(std::fabs(igc.fixes[i].lat_deg - lat), std::fabs(igc.fixes[i].lon_deg - lon));
    if (d < best_d) best_d = d, best = static_cast<std::int64_t>(i - seg.first);
  }
  return best;
}

struct Entry {
  nlohmann::json j;
};

std::vector<nlohmann::json> entries() {
  std::ifstream in(kPeer / "expected.json");
  if (!in) return {};
  const nlohmann::json all = nlohmann::json::parse(in);
  std::vector<nlohmann::json> out;
  for (const auto& e : all) {
    if (e.value("hp", false)) continue;  // the peer's Vincenty variant of the same flight
    const bool heavy = e.value("fixes", 0) > kSplitFixes;
    if (heavy == static_cast<bool>(OPTILINE_PEER_SLOW)) out.push_back(e);
  }
  return out;
}

// Distinct suite names: ctest names the tests of both executables by their gtest names.
#if OPTILINE_PEER_SLOW
TEST(XcPeerSlow, ExpectedFlights) {
#else
TEST(XcPeer, ExpectedFlights) {
#endif
  const auto list = entries();
  if (list.empty()) GTEST_SKIP() << "no peer data under " << kPeer;
  const std::regex official(R"(-xcontest-([0-9]+\.[0-9]+)\.igc$)");
  for (const auto& e : list) {
    const std::string file = e["file"], peer_rules = e["rules"];
    SCOPED_TRACE(file + " " + peer_rules);
    const RuleSet rules = load_rules(our_rules(peer_rules));
    const IgcFile igc = read_igc(kPeer / "flights" / file);
    const model::XcScore s = score_flight(igc, rules);
    EXPECT_EQ(s.status, model::XcStatus::kOptimal);
    EXPECT_GE(s.upper_bound, s.best.score);
    // every solution we report re-scores independently to exactly its score
    const indep::Rules ir = indep::read_rules(rules.name);
    for (const model::XcSolution& sol : s.solutions) {
      if (!sol.found) continue;
      const indep::Result r = indep::rescore(ir, sol);
      EXPECT_TRUE(r.valid) << sol.type << ": " << r.why;
      EXPECT_NEAR(r.score, sol.score, 1e-9) << sol.type;
    }
    std::cout << "[peer] " << file << " " << peer_rules << ": ours " << s.best.name << " "
              << s.best.score << " (" << s.solver_ms << " ms), peer "
              << e["type"].get<std::string>() << " " << e["score"] << "\n";

    std::smatch m;
    if (peer_rules == "XContest" && std::regex_search(file, m, official)) {
      const double published = std::stod(m[1]);
      // the README's window: equal to the published score or up to 0.02 above it, never below
      EXPECT_GE(s.best.score, published - 1e-9) << "published " << published;
      EXPECT_LE(s.best.score, published + 0.02 + 1e-9) << "published " << published;
      std::cout << "[peer]   XContest published " << published << ", ours " << s.best.score << " ("
                << (s.best.score - published >= 0 ? "+" : "") << s.best.score - published << ")\n";
    }

    // The peer's solution under our rules, from its fixes (its cylinder points are moved off
    // the track, so FAI-Cylinders is compared by score only in the README).
    if (peer_rules != "FAI-Cylinders") {
      const FlightDetection detected = detect_flights(igc);
      const FlightSegment seg = detected.flights[detected.default_flight];
      const std::string type_name = e["type"];
      const FlightType* ty = nullptr;
      for (const auto& t : rules.types) {
        if (t.name == type_name) ty = &t;
      }
      ASSERT_NE(ty, nullptr) << "no type named " << type_name;
      std::vector<std::int64_t> tp;
      bool mapped = true;
      for (const auto& p : e["turnpoints"]) {
        tp.push_back(find_fix(igc, seg, p));
        mapped = mapped && tp.back() >= 0;
      }
      std::vector<std::int64_t> cl;
      if (e["closing"].is_array()) {
        for (const auto& p : e["closing"]) {
          cl.push_back(find_fix(igc, seg, p));
          mapped = mapped && cl.back() >= 0;
        }
      }
      if (ty->kind == FlightKind::kOutAndReturn1) tp.resize(1);  // the 2nd TP is the midpoint
      if (!mapped) {
        std::cout << "[peer]   its points lie outside our scored flight: not re-scored\n";
        continue;
      }
      // Re-scored by the independent scorer (rule text, own distances) from our fixes at the
      // peer's points; its closing pair and start/finish as the peer chose them.
      const auto at = [&](std::int64_t local) {
        const Fix& f = igc.fixes[seg.first + static_cast<std::size_t>(local)];
        return indep::Pos{indep::truncate_deg(ir, f.lat_deg), indep::truncate_deg(ir, f.lon_deg)};
      };
      indep::Points pts;
      std::sort(tp.begin(), tp.end());
      std::vector<std::int64_t> ends = cl;
      if (ty->kind == FlightKind::kOpenDistance) {
        for (const auto& p : e["endpoints"]) ends.push_back(find_fix(igc, seg, p));
      }
      if (ends.size() != 2 || ends[0] < 0 || ends[1] < 0) {
        std::cout << "[peer]   its start/finish lie outside our scored flight: not re-scored\n";
        continue;
      }
      for (std::int64_t i : tp) pts.tp.push_back(at(i));
      pts.start = at(ends[0]);
      pts.finish = at(ends[1]);
      pts.ix = {ends[0]};
      pts.ix.insert(pts.ix.end(), tp.begin(), tp.end());
      pts.ix.push_back(ends[1]);
      const indep::Result c = indep::rescore(ir, ir.type(ty->code), pts);
      std::cout << "[peer]   its solution (fixes " << tp[0] << " ...) re-scored independently: "
                << (c.valid ? std::to_string(c.score) : "not valid: " + c.why) << "\n";
      if (c.valid) {
        EXPECT_GE(s.best.score + 1e-9, c.score);
      }
    }
  }
}

}  // namespace
}  // namespace optiline::xc
