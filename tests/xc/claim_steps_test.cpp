// The rule-carrying steps of claim verification (src/xc/claim_steps.hpp), each on its own: the
// in-order matching against a brute-force enumeration, the time order, the type's leg, distance
// and closing rules on both sides of each limit, the score tolerance and the optimum comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "xc/claim_steps.hpp"

namespace optiline::xc::claim_steps {
namespace {

using Near = std::vector<Candidates>;

/** Fix indices from plain integers. */
std::vector<FixIndex> fixes(std::initializer_list<std::int64_t> v) {
  std::vector<FixIndex> out;
  for (std::int64_t i : v) out.emplace_back(i);
  return out;
}

/** Candidates from (fix, offset) pairs. */
Candidates near_of(std::initializer_list<std::pair<std::int64_t, double>> v) {
  Candidates out;
  for (const auto& [fix, offset] : v) out.emplace_back(FixIndex(fix), offset);
  return out;
}

/** The least offset sum over every choice (one candidate per point with candidates) whose fix
 *  indices do not decrease; infinity when none keeps the order. */
double brute_least_sum(const Near& near, std::size_t k = 0, FixIndex after = FixIndex(-1),
                       double sum = 0) {
  if (k == near.size()) return sum;
  if (near[k].empty()) return brute_least_sum(near, k + 1, after, sum);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [fix, offset] : near[k]) {
    if (fix >= after) best = std::min(best, brute_least_sum(near, k + 1, fix, sum + offset));
  }
  return best;
}

TEST(ClaimSteps, MatchInOrderTakesTheLeastSumThatKeepsTheOrder) {
  // By hand: point 0's nearer candidate (fix 50) comes after point 1's only one (fix 20).
  EXPECT_EQ(match_in_order(
                {near_of({{5, 10}, {50, 1}}), near_of({{20, 3}}), near_of({{30, 2}, {60, 0.5}})}),
            fixes({5, 20, 60}));
  EXPECT_EQ(match_in_order({near_of({{50, 1}}), {}, near_of({{20, 3}})}),  // no order: nearest
            fixes({50, -1, 20}));
  std::mt19937 rng(21);
  for (int trial = 0; trial < 300; ++trial) {
    Near near(2 + rng() % 4);
    for (auto& cands : near) {
      std::int64_t fix = static_cast<std::int64_t>(rng() % 5);
      for (std::size_t c = rng() % 4; c > 0; --c, fix += 1 + rng() % 6)
        cands.emplace_back(FixIndex(fix), static_cast<double>(rng() % 50));
    }
    const double least = brute_least_sum(near);
    if (least == std::numeric_limits<double>::infinity()) continue;
    const std::vector<FixIndex> got = match_in_order(near);
    double sum = 0;
    FixIndex prev(-1);
    for (std::size_t k = 0; k < near.size(); ++k) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " point " + std::to_string(k));
      if (near[k].empty()) {
        EXPECT_EQ(got[k], FixIndex(-1));
        continue;
      }
      const auto it = std::find_if(near[k].begin(), near[k].end(),
                                   [&](const auto& c) { return c.first == got[k]; });
      ASSERT_NE(it, near[k].end());
      EXPECT_GE(got[k], prev);
      prev = got[k];
      sum += it->second;
    }
    EXPECT_DOUBLE_EQ(sum, least) << "trial " << trial;
  }
}

TEST(ClaimSteps, TimeOrderFailsOnTheFirstPointThatGoesBack) {
  const std::vector<std::string> roles = {"start", "TP1", "finish"};
  const model::XcClaimCheck ok =
      time_order_check(roles, fixes({0, 5, 10}), {36000, 36010, 36020}, true);
  EXPECT_TRUE(ok.ok);
  EXPECT_EQ(ok.detail, "start 10:00:00 <= TP1 10:00:10 <= finish 10:00:20");
  const model::XcClaimCheck back =
      time_order_check(roles, fixes({0, 10, 5}), {36000, 36100, 36050}, true);
  EXPECT_FALSE(back.ok);
  EXPECT_EQ(back.detail, "finish (10:00:50) comes before TP1 (10:01:40)");
  const model::XcClaimCheck same =
      time_order_check(roles, fixes({0, 5, 5}), {36000, 36010, 36010}, true);
  EXPECT_TRUE(same.ok);  // one fix for two points keeps the order
  const model::XcClaimCheck off =
      time_order_check(roles, fixes({10, -1, 0}), {36020, 0, 36000}, false);
  EXPECT_FALSE(off.ok);  // the points that are on the track are still compared
  const model::XcClaimCheck skipped =
      time_order_check(roles, fixes({0, -1, 10}), {36000, 0, 36020}, false);
  EXPECT_TRUE(skipped.ok);
  EXPECT_EQ(skipped.detail, "start 10:00:00 <= finish 10:00:20 (points off the track not checked)");
}

/** A triangle type with a 25% shortest leg, 10 km minimum and max(0.8 km, 5%) closing. */
FlightType test_triangle() {
  FlightType ty;
  ty.code = "fai";
  ty.name = "FAI";
  ty.kind = FlightKind::kTriangle;
  ty.min_leg_fraction = 0.25;
  ty.min_distance_km = 10;
  ty.closing = {0.8, 0.05, 0};
  return ty;
}

CandidateScore candidate(double distance_km, std::vector<double> legs_km, double gap_km) {
  CandidateScore c;
  c.valid = true;
  c.distance_km = distance_km;
  c.legs_km = std::move(legs_km);
  c.closing_km = gap_km;
  return c;
}

const model::XcClaimCheck& named(const std::vector<model::XcClaimCheck>& checks,
                                 const std::string& name) {
  static const model::XcClaimCheck none{"none", false, ""};
  for (const auto& k : checks) {
    if (k.check == name) return k;
  }
  return none;
}

TEST(ClaimSteps, RuleChecksHoldUpToEachLimitAndFailJustPastIt) {
  const RuleSet rules;  // 2 decimals
  const FlightType ty = test_triangle();
  // Shortest leg: 25.00 of 100 km is allowed, 24.99 is not.
  auto at_limit = rule_checks(rules, ty, candidate(100, {25, 37.5, 37.5}, 5.0));
  EXPECT_TRUE(named(at_limit, "legs").ok) << named(at_limit, "legs").detail;
  EXPECT_TRUE(named(at_limit, "min_distance").ok);
  // Closing limit at 100 km: max(0.8, 5% of 100) = 5.00 km; a 5.000 km gap closes.
  EXPECT_TRUE(named(at_limit, "closing").ok) << named(at_limit, "closing").detail;
  EXPECT_EQ(named(at_limit, "closing").detail, "gap 5.000 km <= limit 5.00 km");
  auto past = rule_checks(rules, ty, candidate(100, {24.99, 37.51, 37.5}, 5.001));
  EXPECT_FALSE(named(past, "legs").ok);
  EXPECT_FALSE(named(past, "closing").ok) << named(past, "closing").detail;
  // Below 16 km the fixed 0.8 km is the limit: 0.80 closes at 10 km, 0.81 does not.
  EXPECT_TRUE(named(rule_checks(rules, ty, candidate(10, {3, 3.5, 3.5}, 0.8)), "closing").ok);
  EXPECT_FALSE(named(rule_checks(rules, ty, candidate(10, {3, 3.5, 3.5}, 0.81)), "closing").ok);
  // Minimum distance 10 km: 10 holds, 9.99 does not.
  EXPECT_FALSE(
      named(rule_checks(rules, ty, candidate(9.99, {3, 3.5, 3.49}, 0)), "min_distance").ok);
  // An open distance has neither closing nor share checks.
  FlightType open_type;
  open_type.kind = FlightKind::kOpenDistance;
  const auto open_checks = rule_checks(rules, open_type, candidate(50, {10, 20, 20}, 0));
  EXPECT_TRUE(open_checks.empty());
}

TEST(ClaimSteps, ScoreAgreesToHalfAHundredthOnBothSides) {
  CandidateScore c = candidate(100, {}, 0);
  c.score = 120.00;
  EXPECT_TRUE(score_check(120.004, c, true, "f").ok);
  EXPECT_TRUE(score_check(119.996, c, true, "f").ok);
  EXPECT_FALSE(score_check(120.006, c, true, "f").ok);
  EXPECT_FALSE(score_check(119.994, c, true, "f").ok);
  c.valid = false;  // the type's rules fail: no claimed score is right
  const model::XcClaimCheck bad = score_check(120.00, c, true, "f");
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.detail,
            "claimed 120.00, computed from the matched fixes 0 (the type's rules fail)");
}

TEST(ClaimSteps, OptimumComparisonSaysWhichSideTheClaimIsOn) {
  model::XcScore score;
  score.status = model::XcStatus::kOptimal;
  score.best.type = "fai";
  score.best.name = "FAI";
  score.best.found = true;
  score.best.score = 120;
  score.best.distance_km = 100;
  score.best.multiplier = 1.2;
  auto compared = [&](double computed, bool all_matched) {
    model::XcClaim out;
    out.type = "fai";
    out.computed_score = computed;
    compare_with_optimum(score, "FAI", all_matched, out);
    return out;
  };
  const model::XcClaim lower = compared(100, true);
  EXPECT_DOUBLE_EQ(lower.better_by, 20);
  EXPECT_EQ(lower.optimum_detail.rfind("a better solution exists: FAI", 0), 0u)
      << lower.optimum_detail;
  const model::XcClaim equal = compared(119.996, true);
  EXPECT_DOUBLE_EQ(equal.better_by, 0);
  EXPECT_EQ(equal.optimum_detail.rfind("no better solution", 0), 0u) << equal.optimum_detail;
  const model::XcClaim above = compared(120.01, true);
  EXPECT_NE(above.optimum_detail.find("a bug in the optimiser"), std::string::npos);
  const model::XcClaim off = compared(100, false);
  EXPECT_DOUBLE_EQ(off.better_by, 0);
  EXPECT_EQ(off.optimum_detail.rfind("not compared with the optimum", 0), 0u);
  score.status = model::XcStatus::kLimit;  // an unproven optimum can be beaten
  EXPECT_EQ(compared(120.01, true).optimum_detail.rfind("no better solution", 0), 0u);
}

}  // namespace
}  // namespace optiline::xc::claim_steps
