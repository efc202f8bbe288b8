// The FAI out-and-return (out_and_return_1) node bound where the lat/lon average of start and
// finish, which the rule turns at, lies furthest from the 3-D average the bound measures to:
// high latitudes and the longest closing limit a rule file may set (10 km). The bound of every
// single-candidate node must be at least the candidate's exact score, and the search must find
// the exhaustive optimum where a bound short by a few metres would prune it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "oracle.hpp"
#include "xc/node_bounds.hpp"
#include "xc/solver.hpp"
#include "xc/tree_queries.hpp"

namespace optiline::xc {
namespace {

/** An out-and-return rule set with a `limit_km` fixed closing limit (no deduction) and legs and
 *  distance rounded to the metre, so a bound short by metres shows after rounding. */
RuleSet oar_rules(const std::string& earth, double limit_km) {
  const std::string limit = std::to_string(limit_km);
  return parse_rules(R"({"format": "optiline-xc-rules/1", "name": "oar-test", "title": "t",
    "version": "1", "source": "test", "source_date": "2026-12-12", "earth_model": ")" +
                         earth + R"(", "rounding": {"leg_decimals": 3, "final_decimals": 3},
    "types": [{"code": "oar", "name": "OAR", "kind": "out_and_return_1", "multiplier": 1.0,
               "closing": {"fixed_km": )" +
                         limit + ", \"free_km\": " + limit + "}}]}",
                     "oar-test.json");
}

/** The bound of the node holding exactly fixes 0, 1, 2 of `q`'s track (start, turn, finish). */
double single_candidate_bound(TreeQueries& q, const RuleSet& rules) {
  NodeBounds bounds(q, rules);
  BBNode n;
  n.family = kFamilyOar1;
  n.alive = 1;
  const std::int64_t leaf0 = q.tree().leaves();
  for (int i = 0; i < 3; ++i) n.r[i] = static_cast<std::int32_t>(leaf0 + i);
  return bounds.bound(n, {0.0});
}

struct Case {
  const char* earth;
  double lat_deg;
};

class OarMidpointBound : public ::testing::TestWithParam<Case> {};

// Start and finish 9.94 km apart (just inside the 10 km limit) at every 15 degrees of bearing,
// the turnpoint 20 km from their midpoint at every 15 degrees: the bound of each candidate's
// node is at least its exact score. The lat/lon average is up to g^2 / 8R sqrt(1 + 4/3 tan^2 lat)
// from the 3-D average (1.97 m at the equator, 6.5 m at 70 degrees, 65 m at 88 degrees).
TEST_P(OarMidpointBound, CoversEveryCandidateAtTheLongestClosingLimit) {
  const Case c = GetParam();
  const RuleSet rules = oar_rules(c.earth, 10.0);
  const geo::LatLon centre{c.lat_deg, 20.0};
  int checked = 0;
  double worst_margin_km = 1e9;
  for (int pair_deg = 0; pair_deg < 180; pair_deg += 15) {
    const geo::LatLon s = geo::sphere_destination(centre, pair_deg + 180.0, 4.97);
    const geo::LatLon e = geo::sphere_destination(centre, pair_deg, 4.97);
    for (int turn_deg = 0; turn_deg < 360; turn_deg += 15) {
      const geo::LatLon t = geo::sphere_destination(centre, turn_deg, 20.0);
      TreeQueries q({s, t, e}, rules.earth);
      const CandidateScore exact = score_out_and_return1(rules, rules.types[0], q, 0, 1, 2);
      ASSERT_TRUE(exact.valid) << "gap " << exact.closing_km << " km";
      const double bound = single_candidate_bound(q, rules);
      EXPECT_GE(bound, exact.score) << "pair bearing " << pair_deg << ", turn bearing " << turn_deg;
      worst_margin_km = std::min(worst_margin_km, bound - exact.score);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12 * 24);
  // Beyond 89 degrees the bound does not prune (it holds, but the midpoint is not measured).
  if (std::abs(c.lat_deg) > 89) {
    EXPECT_GT(worst_margin_km, 1000);
    return;
  }
  // Two-sided: the bound stays within twice the offset on each of the two legs (plus rounding).
  const double tan_lat = std::tan(std::abs(c.lat_deg) * 3.14159265358979323846 / 180);
  const double offset_km = 9.94 * 9.94 / (8 * 6371) * std::sqrt(1 + 4.0 / 3 * tan_lat * tan_lat);
  EXPECT_LT(worst_margin_km, 4 * offset_km + 0.01);
}

INSTANTIATE_TEST_SUITE_P(Latitudes, OarMidpointBound,
                         ::testing::Values(Case{"sphere", 0}, Case{"sphere", 45},
                                           Case{"sphere", 70}, Case{"wgs84", 70},
                                           Case{"sphere", 85}, Case{"wgs84", 88.5},
                                           Case{"wgs84", -75}, Case{"wgs84", 89.5}),
                         [](const auto& p) {
                           std::string n = std::string(p.param.earth) + "_" +
                                           std::to_string(static_cast<int>(p.param.lat_deg));
                           for (char& ch : n) ch = ch == '-' ? 'S' : ch;
                           return n;
                         });

// Two start/finish pairs at 70 N: pair A where the lat/lon midpoint lies furthest beyond the
// 3-D midpoint (the best candidate), pair B, 3 m shorter, where the two midpoints coincide in
// the horizontal (a north-south pair). A bound short by the 6.5 m offset
// lets B's score prune A; the search must find A, as the exhaustive oracle does.
TEST(OarMidpointSearch, FindsTheOptimumAShortBoundWouldPrune) {
  const RuleSet rules = oar_rules("sphere", 10.0);
  const geo::LatLon turn{70.0, 20.0};
  // A: the pair bearing and side of the turnpoint where the lat/lon midpoint gains most over
  // the great-circle midpoint (searched on a 5 degree grid).
  double best_gain = -1;
  geo::LatLon as, ae;
  for (int side = 0; side < 360; side += 5) {
    const geo::LatLon mid = geo::sphere_destination(turn, side, 25.0);
    for (int pair_deg = 0; pair_deg < 180; pair_deg += 5) {
      const geo::LatLon s = geo::sphere_destination(mid, pair_deg + 180.0, 4.97);
      const geo::LatLon e = geo::sphere_destination(mid, pair_deg, 4.97);
      const double gain = geo::sphere_distance_km(turn, out_and_return_mid(s, e)) - 25.0;
      if (gain > best_gain) best_gain = gain, as = s, ae = e;
    }
  }
  ASSERT_GT(best_gain, 0.005);  // the offset this test is about: over 5 m
  const double leg_a = geo::sphere_distance_km(turn, out_and_return_mid(as, ae));
  // B: north-south around its own turnpoint 15 km to the side (a copy of A's would close with
  // it), on the far side, its midpoint 3 m nearer its turnpoint than A's. The pairs lie over
  // 40 km apart and each more than 10 km from the other's turnpoint, so only A and B close.
  const double side_a = geo::sphere_bearing_deg(turn, out_and_return_mid(as, ae));
  const geo::LatLon turn_b = geo::sphere_destination(turn, side_a + 90.0, 15.0);
  const geo::LatLon mid_b = geo::sphere_destination(turn_b, side_a + 180.0, leg_a - 0.003);
  const geo::LatLon bs = geo::sphere_destination(mid_b, 180.0, 4.97);
  const geo::LatLon be = geo::sphere_destination(mid_b, 0.0, 4.97);
  const std::vector<geo::LatLon> track{as, turn, ae, bs, turn_b, be};
  test::BruteQueries brute(track, rules.earth);
  const std::vector<CandidateScore> want = test::oracle_best(rules, brute);
  ASSERT_TRUE(want[0].valid);
  EXPECT_EQ(want[0].start, 0);  // the oracle's optimum is pair A ...
  EXPECT_EQ(want[0].finish, 2);
  EXPECT_NEAR(want[0].score, 2 * leg_a, 0.002);  // ... 6 m above B's
  Solver solver(track, rules);
  SolverOptions o;
  o.prove_all_types = true;
  const SolverResult got = solver.solve(o);
  ASSERT_EQ(got.types.size(), 1u);
  EXPECT_EQ(got.types[0].status, SolveStatus::kOptimal);
  EXPECT_EQ(got.types[0].best.score, want[0].score);
  EXPECT_EQ(got.types[0].best.start, 0);
  EXPECT_EQ(got.types[0].best.finish, 2);
}

// NodeBounds keeps the halves of the corner-path and shared-vertex bounds by the ranges they
// depend on (a child shares one half with its parent). Over thousands of random nodes, children
// of the last one half the time, the bound and the types kept of every node are those of a
// NodeBounds that has seen no other node.
TEST(NodeBoundsHalves, AreTheSameKeptAsComputedFresh) {
  // XContest's open distance (no cylinders: both bounds), alone: no closing searches
  RuleSet rules = load_rules("xcontest");
  std::erase_if(rules.types,
                [](const FlightType& t) { return t.kind != FlightKind::kOpenDistance; });
  ASSERT_EQ(rules.types.size(), 1u);
  std::mt19937 rng(11);
  int checked = 0;
  for (const auto& [name, track] : test::synthetic_tracks(400)) {
    SCOPED_TRACE(name);
    TreeQueries q(track, rules.earth);
    q.prepare_furthest_bounds();
    NodeBounds kept(q, rules);
    const std::vector<double> floors(rules.types.size(), 0.0);
    const std::int64_t leaves = q.tree().leaves();
    std::uniform_int_distribution<std::int64_t> node(1, 2 * leaves - 1);
    BBNode n;
    n.family = kFamilyTriple;
    for (int k = 0; k < 600; ++k) {
      const int split = static_cast<int>(rng() % 3);
      if (k > 0 && rng() % 2 == 0 && n.r[split] < leaves) {
        n.r[split] = static_cast<std::int32_t>(2 * n.r[split] + rng() % 2);  // a child
      } else {
        for (std::int32_t& r : n.r) r = static_cast<std::int32_t>(node(rng));
      }
      if (q.tree().count(n.r[0]) == 0 || q.tree().count(n.r[1]) == 0 ||
          q.tree().count(n.r[2]) == 0) {
        continue;
      }
      n.alive = static_cast<std::uint16_t>((1u << rules.types.size()) - 1);
      BBNode fresh_node = n;
      const double got = kept.bound(n, floors);
      NodeBounds fresh(q, rules);
      ASSERT_EQ(got, fresh.bound(fresh_node, floors)) << n.r[0] << " " << n.r[1] << " " << n.r[2];
      ASSERT_EQ(n.alive, fresh_node.alive);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

// Where the processor has AVX2 the corner bounds run four corners at a time, else two (SSE2):
// over random nodes of every synthetic track, with and without cylinders, both give the same
// double for every node (before and after rounding), so the search and its answers do not
// depend on the processor.
TEST(NodeBoundsLanes, AreTheSameFourAsTwoAtATime) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this processor";
#else
  GTEST_SKIP() << "not x86-64";
#endif
  std::mt19937 rng(5);
  int checked = 0;
  for (const char* rn : {"xcontest", "fai-cylinders"}) {
    RuleSet rules = load_rules(rn);
    std::erase_if(rules.types,
                  [](const FlightType& t) { return t.kind != FlightKind::kOpenDistance; });
    ASSERT_EQ(rules.types.size(), 1u);
    for (const auto& [name, track] : test::synthetic_tracks(300)) {
      SCOPED_TRACE(std::string(rn) + " / " + name);
      TreeQueries q(track, rules.earth);
      q.prepare_furthest_bounds();
      NodeBounds four(q, rules);
      NodeBounds::force_sse2(true);
      NodeBounds two(q, rules);
      NodeBounds::force_sse2(false);
      const std::vector<double> floors(rules.types.size(), 0.0);
      std::uniform_int_distribution<std::int64_t> node(1, 2 * q.tree().leaves() - 1);
      for (int k = 0; k < 1000; ++k) {
        BBNode n;
        n.family = kFamilyTriple;
        for (std::int32_t& r : n.r) r = static_cast<std::int32_t>(node(rng));
        if (q.tree().count(n.r[0]) == 0 || q.tree().count(n.r[1]) == 0 ||
            q.tree().count(n.r[2]) == 0) {
          continue;
        }
        n.alive = 1;
        BBNode m = n;
        ASSERT_EQ(four.corner_path_bound(n), two.corner_path_bound(n))
            << n.r[0] << " " << n.r[1] << " " << n.r[2];
        ASSERT_EQ(four.shared_vertex_bound(n), two.shared_vertex_bound(n));
        ASSERT_EQ(four.bound(n, floors), two.bound(m, floors));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace optiline::xc
