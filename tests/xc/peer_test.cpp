// The peer's test flights (../shared/peers/igc-xc-score, skipped when absent): every flight of
// its expected.json scored under the listed rules, proven optimal; the peer's own solution,
// re-scored under our rules from its fixes, never beats ours; on `*-xcontest-NNN.NN.igc` the
// XContest score is never below the published NNN.NN - 0.01. Built twice: the heavy flights
// (over kSplitFixes fixes) in xc_peer_slow_test (label slow, not run under the sanitizers).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "xc/flight.hpp"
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
    EXPECT_EQ(s.status, "optimal");
    EXPECT_GE(s.upper_bound, s.best.score);
    std::cout << "[peer] " << file << " " << peer_rules << ": ours " << s.best.name << " "
              << s.best.score << " (" << s.solver_ms << " ms), peer "
              << e["type"].get<std::string>() << " " << e["score"] << "\n";

    std::smatch m;
    if (peer_rules == "XContest" && std::regex_search(file, m, official)) {
      const double published = std::stod(m[1]);
      EXPECT_GE(s.best.score, published - 0.01 - 1e-9) << "published " << published;
      std::cout << "[peer]   XContest published " << published << ", ours " << s.best.score << " ("
                << (s.best.score - published >= 0 ? "+" : "") << s.best.score - published << ")\n";
    }

    // The peer's solution under our rules, from its fixes (its cylinder points are moved off
    // the track, so FAI-Cylinders is compared by score only in the README).
    if (peer_rules != "FAI-Cylinders") {
      const FlightSegment seg = igc.flights[igc.default_flight];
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
      Solver solver(scored_track(igc, seg, rules), rules);
      TrackQueries& q = solver.queries();
      std::sort(tp.begin(), tp.end());
      CandidateScore c;
      switch (ty->kind) {
        case FlightKind::kOpenDistance:
          c = score_open(rules, *ty, q, tp[0], tp[1], tp[2]);
          break;
        case FlightKind::kTriangle:
          c = score_triangle(rules, *ty, q, tp[0], tp[1], tp[2]);
          break;
        case FlightKind::kOutAndReturn2:
          c = score_out_and_return2(rules, *ty, q, tp[0], tp[1]);
          break;
        case FlightKind::kOutAndReturn1:
          c = score_out_and_return1(rules, *ty, q, cl[0], tp[0], cl[1]);
          break;
      }
      std::cout << "[peer]   its solution (fixes " << tp[0] << " ...) under our rules: "
                << (c.valid ? std::to_string(c.score) : std::string("not valid")) << "\n";
      if (c.valid) {
        EXPECT_GE(s.best.score, c.score);
      }
    }
  }
}

}  // namespace
}  // namespace optiline::xc
