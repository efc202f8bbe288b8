// The solver against the independent re-scorer (independent_scorer.hpp: the rule files' text,
// own distances and rounding, no code shared with src/xc): on tracks of several hundred fixes,
// with the seeding switched off so that the branch and bound alone finds every optimum, each
// type's score equals the independent exhaustive optimum exactly, and each reported solution
// re-scores independently to exactly its score. Plus the rounding and the rule arithmetic.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "independent_scorer.hpp"
#include "oracle.hpp"
#include "xc/solver.hpp"
#include "xc_indep_support.hpp"

namespace optiline::xc {
namespace {

TEST(XcIndependent, RoundsHalfUpOnTheExactValue) {
  EXPECT_EQ(indep::round_units(0.125, 2), 13);  // exactly representable: a tie, rounded up
  EXPECT_EQ(indep::round_units(0.375, 2), 38);
  EXPECT_EQ(indep::round_units(1.005, 2), 100);  // 1.00499999999999989...
  EXPECT_EQ(indep::round_units(2.675, 2), 267);  // 2.67499999999999982...
  EXPECT_EQ(indep::round_units(0.25, 1), 3);
  EXPECT_EQ(indep::round_units(12.3449, 2), 1234);
  EXPECT_EQ(indep::round_units(12.345000001, 2), 1235);
  EXPECT_EQ(indep::round_units(0, 2), 0);
}

TEST(XcIndependent, ReadsEveryBuiltInRuleFile) {
  for (const std::string& name : builtin_rule_names()) {
    const indep::Rules r = indep::read_rules(name);
    const RuleSet ours = load_rules(name);
    ASSERT_EQ(r.types.size(), ours.types.size()) << name;
    for (std::size_t t = 0; t < r.types.size(); ++t) EXPECT_EQ(r.types[t].code, ours.types[t].code);
  }
  EXPECT_EQ(indep::read_rules("xcontest").type("closed_fai_triangle").relative, 0.05);
}

/** Several hundred fixes: more than the seeding's 110 thinned points. */
constexpr std::size_t kFixes = 320;

class XcIndependentRules : public ::testing::TestWithParam<std::string> {};

TEST_P(XcIndependentRules, SearchFindsTheExhaustiveOptimumSeededOrNot) {
  const RuleSet rules = load_rules(GetParam());
  std::set<std::string> covered;  // types with a valid optimum on some track
  for (const auto& [name, track] : test::synthetic_tracks(kFixes)) {
    // The straight line (degenerate triangles, a plateau of near ties) takes millions of
    // nodes at this size; it is compared at 36 fixes in xc_solver_test.
    if (std::string(name) == "straight") continue;
    const std::vector<double> want = test::indep_optimum(rules, track);
    for (std::size_t t = 0; t < want.size(); ++t) {
      if (want[t] > 0) covered.insert(rules.types[t].code);
    }
    for (const bool seeded : {false, true}) {
      SCOPED_TRACE(std::string(name) + " / " + GetParam() + (seeded ? " seeded" : " unseeded"));
      Solver solver(track, rules);
      SolverOptions o;
      o.prove_all_types = true;
      o.seed_incumbents = seeded;
      const SolverResult got = solver.solve(o);
      EXPECT_EQ(got.status, SolveStatus::kOptimal);
      test::expect_independent(rules, track, got, want);
    }
  }
  // every type met a real optimum (UK tiers of 35 km and more are met in rule_boundary_test)
  for (const FlightType& t : rules.types) {
    if (t.min_distance_km < 30) {
      EXPECT_TRUE(covered.count(t.code)) << t.code << " never found";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, XcIndependentRules, ::testing::ValuesIn(builtin_rule_names()),
                         [](const auto& p) {
                           std::string s = p.param;
                           for (char& c : s) c = c == '-' ? '_' : c;
                           return s;
                         });

}  // namespace
}  // namespace optiline::xc
