// Solution traits (src/model/xc_traits.hpp): the scorer fills them from the rule set, a reader of
// the score file gets the same traits back from the rule record, and the file never writes them
// (each rule once, in rules.types). Expected values are the rule files' own numbers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/atomic_file.hpp"
#include "model/xc_arithmetic.hpp"
#include "model/xc_traits.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

model::XcScore score_example(const std::string& rules) {
  const std::string path =
      std::string(OPTILINE_SOURCE_DIR) + "/examples/sim-flat-triangle-seed3.igc";
  const IgcFile igc = parse_igc(core::read_file(path, 1 << 24), path);
  return score_flight(igc, load_rules(rules));
}

const model::XcSolution& solution(const model::XcScore& s, const std::string& type) {
  for (const auto& sol : s.solutions) {
    if (sol.type == type) return sol;
  }
  ADD_FAILURE() << "no solution of type " << type;
  return s.best;
}

TEST(XcTraits, ScorerFillsTheRuleSharesOfEachLeague) {
  const model::XcScore uk = score_example("xcleague");
  const model::XcSolution& flat = solution(uk, "flat_triangle_5");
  EXPECT_EQ(flat.kind, model::XcFlightKind::kTriangle);
  EXPECT_TRUE(flat.closed);
  EXPECT_DOUBLE_EQ(flat.min_leg_percent, 15);  // UK XC League flat triangle: 15% .. 45%
  EXPECT_DOUBLE_EQ(flat.max_leg_percent, 45);
  const model::XcScore xcontest = score_example("xcontest");
  const model::XcSolution& fai = solution(xcontest, "fai_triangle");
  EXPECT_EQ(fai.kind, model::XcFlightKind::kTriangle);
  EXPECT_DOUBLE_EQ(fai.min_leg_percent, 28);
  EXPECT_DOUBLE_EQ(fai.max_leg_percent, 0);
  const model::XcSolution& open = solution(xcontest, "free_flight");
  EXPECT_EQ(open.kind, model::XcFlightKind::kOpenDistance);
  EXPECT_FALSE(open.closed);
  ASSERT_TRUE(flat.found);
  double lo = 100, hi = 0;
  for (const auto& leg : flat.legs) lo = std::min(lo, leg.percent), hi = std::max(hi, leg.percent);
  EXPECT_DOUBLE_EQ(flat.shortest_leg_percent, lo);
  EXPECT_DOUBLE_EQ(flat.longest_leg_percent, hi);
  EXPECT_GT(hi, lo);
}

TEST(XcTraits, NotWrittenAndReadBackFromTheRuleRecord) {
  const model::XcScore s = score_example("xcleague");
  const nlohmann::json j = s;
  for (const char* key : {"kind", "closed", "min_leg_percent", "max_leg_percent",
                          "shortest_leg_percent", "longest_leg_percent"}) {
    EXPECT_FALSE(j.at("best").contains(key)) << key;
  }
  model::XcScore back = j.get<model::XcScore>();
  EXPECT_DOUBLE_EQ(back.solutions[0].min_leg_percent, 0);  // not in the file ...
  model::fill_traits(back);                                // ... but in its rule record
  ASSERT_EQ(back.solutions.size(), s.solutions.size());
  for (std::size_t i = 0; i < s.solutions.size(); ++i) {
    const auto &a = s.solutions[i], &b = back.solutions[i];
    EXPECT_EQ(a.kind, b.kind) << a.type;
    EXPECT_EQ(a.closed, b.closed) << a.type;
    EXPECT_EQ(a.min_leg_percent, b.min_leg_percent) << a.type;
    EXPECT_EQ(a.max_leg_percent, b.max_leg_percent) << a.type;
    EXPECT_EQ(a.shortest_leg_percent, b.shortest_leg_percent) << a.type;
    EXPECT_EQ(a.longest_leg_percent, b.longest_leg_percent) << a.type;
  }
}

TEST(XcTraits, FilesWithoutRuleRecordsFallBackToTheGeometry) {
  model::XcScore s = score_example("xcleague");
  s.rules.types.clear();  // a file written before rule records existed
  model::fill_traits(s);
  for (const auto& sol : s.solutions) {
    if (!sol.found) continue;
    EXPECT_EQ(sol.closed, !sol.closing.empty()) << sol.type;
    EXPECT_DOUBLE_EQ(sol.min_leg_percent, 0) << sol.type;
  }
  EXPECT_EQ(solution(s, "flat_triangle_5").kind, model::XcFlightKind::kTriangle);
  EXPECT_EQ(solution(s, "turnpoint_flight").kind, model::XcFlightKind::kOpenDistance);
}

}  // namespace
// Leg shares are rounded once, from the exact share of the scored legs, and shown beside the
// rule's threshold. Legs 28.654 / 35.673 / 35.673 km (shares 28.654 %, 35.673 %): the share the
// JSON holds rounded to 0.01 (28.65) shown to 0.1 read 28.6; once rounded it reads 28.65.
TEST(XcLegShares, RoundedOnceBesideTheThreshold) {
  model::XcSolution s;
  s.legs = {{28.654, 28.65, 0}, {35.673, 35.67, 0}, {35.673, 35.67, 0}};
  s.min_leg_percent = 28;
  EXPECT_EQ(model::leg_share_text(s, 0), "28.65% >= 28%");
  EXPECT_EQ(model::leg_share_text(s, 1), "35.67% >= 28%");
  // 28.656 % reads 28.66
  s.legs = {{28.656, 0, 0}, {35.672, 0, 0}, {35.672, 0, 0}};
  EXPECT_EQ(model::leg_share_text(s, 0), "28.66% >= 28%");
  // below the threshold (a claim's legs) and a maximum share (UK XC League): both sides shown
  s.legs = {{27.9, 0, 0}, {36.05, 0, 0}, {36.05, 0, 0}};
  EXPECT_EQ(model::leg_share_text(s, 0), "27.90% < 28%");
  s.min_leg_percent = 0;
  s.max_leg_percent = 36;
  EXPECT_EQ(model::leg_share_text(s, 1), "36.05% > 36%");
  EXPECT_EQ(model::leg_share_text(s, 0), "27.90% <= 36%");
  s.max_leg_percent = 0;
  EXPECT_EQ(model::leg_share_text(s, 0), "27.90%");
}

// Per-leg times and speeds from the turnpoint fixes: an open distance start 10:00:00, TP1
// 10:30:00, TP2 11:00:00, TP3 11:15:00, finish 12:00:00 (legs 20, 10, 5, 15 km).
TEST(XcLegTimes, FromTheTurnpointFixes) {
  model::XcSolution s;
  s.found = true;
  auto pt = [](const std::string& t, std::int64_t fix) {
    model::XcPoint p;
    p.time_utc = "2022-07-16T" + t + "Z";
    p.fix = fix;
    return p;
  };
  s.endpoints = {pt("10:00:00", 0), pt("12:00:00", 4)};
  s.turnpoints = {pt("10:30:00", 1), pt("11:00:00", 2), pt("11:15:00", 3)};
  s.legs = {{20, 0, 0}, {10, 0, 0}, {5, 0, 0}, {15, 0, 0}};
  s.distance_km = 50;
  const auto legs = model::leg_timings(s);
  ASSERT_EQ(legs.size(), 4u);
  EXPECT_EQ(legs[0].from, "start");
  EXPECT_EQ(legs[0].to, "TP1");
  EXPECT_DOUBLE_EQ(legs[0].duration_s, 1800);
  EXPECT_DOUBLE_EQ(legs[0].speed_kmh, 40);
  EXPECT_DOUBLE_EQ(legs[2].duration_s, 900);
  EXPECT_DOUBLE_EQ(legs[2].speed_kmh, 20);
  EXPECT_EQ(legs[3].to, "finish");
  EXPECT_DOUBLE_EQ(legs[3].speed_kmh, 20);
  EXPECT_DOUBLE_EQ(model::route_duration_s(s), 7200);
  // A triangle's last leg, back to TP1, is flown to the closing end and from the closing start
  // (20 min + 10 min); across midnight the day wraps.
  model::XcSolution t;
  t.found = true;
  t.closed = true;  // the solution's trait (fill_traits), which leg_timings asks
  t.closing = {pt("23:00:00", 0), pt("00:30:00", 4)};
  t.turnpoints = {pt("23:10:00", 1), pt("23:40:00", 2), pt("00:10:00", 3)};
  t.legs = {{10, 0, 0}, {10, 0, 0}, {10, 0, 0}};
  const auto tl = model::leg_timings(t);
  ASSERT_EQ(tl.size(), 3u);
  EXPECT_DOUBLE_EQ(tl[1].duration_s, 1800);
  EXPECT_EQ(tl[2].to, "TP1 (via the closing points)");
  EXPECT_TRUE(tl[2].to_utc.empty());
  EXPECT_DOUBLE_EQ(tl[2].duration_s, 1800);
  EXPECT_DOUBLE_EQ(tl[2].speed_kmh, 20);
  EXPECT_DOUBLE_EQ(tl[0].duration_s + tl[1].duration_s + tl[2].duration_s, 5400);
  EXPECT_DOUBLE_EQ(model::route_duration_s(t), 5400);
  // A turnpoint that is no fix (FAI out-and-return midpoint) leaves its legs untimed.
  t.turnpoints[1].fix = -1;
  EXPECT_LT(model::leg_timings(t)[0].duration_s, 0);
}

}  // namespace optiline::xc
