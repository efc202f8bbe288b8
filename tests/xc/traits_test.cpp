// Solution traits (src/model/xc_traits.hpp): the scorer fills them from the rule set, a reader of
// the score file gets the same traits back from the rule record, and the file never writes them
// (each rule once, in rules.types). Expected values are the rule files' own numbers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/atomic_file.hpp"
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
}  // namespace optiline::xc
