// The exact solver against an exhaustive oracle: for every built-in rule set and every flight
// type, on small synthetic and thinned real tracks, the solver's score equals the oracle's (same
// candidate functions, same rounding), its solution re-scores to the same value, and the status
// is optimal. Also the tree queries against brute force and the limit status.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "oracle.hpp"
#include "xc/flight.hpp"
#include "xc/flight_detect.hpp"
#include "xc/free_flight_dp.hpp"
#include "xc/seeding.hpp"
#include "xc/solver.hpp"
#include "xc/tree_queries.hpp"
#include "xc_indep_support.hpp"

#ifndef OPTILINE_XC_SLOW
#define OPTILINE_XC_SLOW 0  // 1 in xc_solver_slow_test: the long oracle comparisons
#endif

namespace optiline::xc {
namespace {

using test::BruteQueries;

/** Types whose oracle found a valid solution, per rule set (coverage of the comparisons). */
std::map<std::string, std::set<std::string>>& covered() {
  static std::map<std::string, std::set<std::string>> c;
  return c;
}

void expect_matches_oracle(const std::string& what, const std::vector<geo::LatLon>& track,
                           const RuleSet& rules) {
  SCOPED_TRACE(what + " / " + rules.name);
  BruteQueries brute(track, rules.earth);
  const std::vector<CandidateScore> want = test::oracle_best(rules, brute);
  Solver solver(track, rules);
  SolverOptions o;
  o.prove_all_types = true;
  const SolverResult got = solver.solve(o);
  ASSERT_EQ(got.types.size(), rules.types.size());
  EXPECT_NE(got.status, SolveStatus::kLimit);
  // the independent re-scorer (rule text, own distances): same optimum, same solution scores
  test::expect_independent(
      rules, track, got,
      track.size() <= 400 ? test::indep_optimum(rules, track) : std::vector<double>{});
  double best_want = 0;
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    SCOPED_TRACE(rules.types[t].code);
    const TypeSolution& ts = got.types[t];
    EXPECT_EQ(ts.found, want[t].valid);
    if (!want[t].valid) {
      EXPECT_EQ(ts.status, SolveStatus::kNoSolution);
      continue;
    }
    best_want = std::max(best_want, want[t].score);
    covered()[rules.name].insert(rules.types[t].code);
    EXPECT_EQ(ts.status, SolveStatus::kOptimal);
    EXPECT_EQ(ts.best.score, want[t].score);
    EXPECT_GE(ts.upper_bound, ts.best.score);
    // the reported solution is valid: re-scored by brute force it gives the same score
    ASSERT_TRUE(ts.found) << "the oracle found a solution the solver did not";
    const CandidateScore again = test::rescore(rules, rules.types[t], brute, ts.best);
    EXPECT_TRUE(again.valid);
    EXPECT_EQ(again.score, ts.best.score);
  }
  // Proving only the overall best gives the same best score.
  Solver quick(track, rules);
  const SolverResult q = quick.solve(SolverOptions{});
  double best_got = 0;
  for (const TypeSolution& ts : q.types) {
    if (ts.found) best_got = std::max(best_got, ts.best.score);
    EXPECT_TRUE(ts.status == SolveStatus::kOptimal || ts.status == SolveStatus::kDominated ||
                ts.status == SolveStatus::kNoSolution);
  }
  EXPECT_EQ(best_got, best_want);
  test::expect_independent(rules, track, q);
}

#if !OPTILINE_XC_SLOW
TEST(XcSolver, MatchesOracleOnSyntheticTracks) {
  covered().clear();
  for (const auto& [name, track] : test::synthetic_tracks(36)) {
    for (const std::string& r : builtin_rule_names())
      expect_matches_oracle(name, track, load_rules(r));
  }
  // Every flight type met a real solution somewhere (the comparisons are not all "none"),
  // except the UK tiers above the synthetic tracks' size.
  for (const std::string& r : builtin_rule_names()) {
    const RuleSet rs = load_rules(r);
    for (const FlightType& t : rs.types) {
      if (t.min_distance_km > 30) continue;
      EXPECT_TRUE(covered()[r].count(t.code)) << r << " " << t.code << " never found";
    }
  }
}

TEST(XcSolver, MatchesOracleOnThinnedPeerFlights) {
  bool any = false;
  for (const char* f : {"tri.igc", "marcourt.igc", "flat-xcontest-8.01.igc", "d3p.igc"}) {
    const auto track = test::peer_flight(f, 40);
    if (track.empty()) continue;
    any = true;
    for (const std::string& r : builtin_rule_names())
      expect_matches_oracle(f, track, load_rules(r));
  }
  if (!any) GTEST_SKIP() << "peer flights not found under " << OPTILINE_SHARED_DIR;
}

#endif  // !OPTILINE_XC_SLOW

#if OPTILINE_XC_SLOW
TEST(XcSolver, MatchesOracleOnLongerSyntheticTracks) {
  // Sphere sets only on the longer tracks: the exhaustive search is O(n^3) per type.
  for (const auto& [name, track] : test::synthetic_tracks(90)) {
    for (const char* r : {"xcontest", "ffvl"}) expect_matches_oracle(name, track, load_rules(r));
  }
}

TEST(XcSolver, MatchesOracleOnThePeersCounterexamples) {
  // igc-xc-score reports "optimal" below the true best on marcourt.igc (FFVL free distance: its
  // bound rounds the total while the score rounds each leg) and on tri.igc thinned to every 5th
  // fix (FFVL FAI triangle: its 28% test compares a rounded with an unrounded sum).
  const auto marcourt = test::peer_flight("marcourt.igc", 1000);  // the whole flight
  const auto tri = test::peer_flight("tri.igc", 4514 / 5);
  if (marcourt.empty() || tri.empty()) GTEST_SKIP() << "peer flights not found";
  for (const std::string& r : builtin_rule_names())
    expect_matches_oracle("marcourt", marcourt, load_rules(r));
  RuleSet fai_only = load_rules("ffvl");
  fai_only.types = {fai_only.types[2]};  // the FAI triangle alone: O(n^3) on ~860 fixes
  expect_matches_oracle("tri/5", tri, fai_only);
}

#else

TEST(XcSolver, TreeQueriesMatchBruteForce) {
  for (geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
    auto tracks = test::synthetic_tracks(400);
    for (const auto& [name, track] : tracks) {
      SCOPED_TRACE(name);
      BruteQueries brute(track, m);
      RuleSet rs = load_rules("xcontest");
      rs.earth = m;
      Solver solver(track, rs);
      TrackQueries& q = solver.queries();
      std::mt19937 rng(7);
      const std::int64_t n = static_cast<std::int64_t>(track.size());
      std::uniform_int_distribution<std::int64_t> pick(0, n - 1);
      for (int k = 0; k < 300; ++k) {
        std::int64_t b = pick(rng), a = pick(rng);
        if (b > a) std::swap(b, a);
        EXPECT_EQ(q.closing(b, a).gap_km, brute.closing(b, a).gap_km) << b << " " << a;
        const std::int64_t t = pick(rng);
        EXPECT_EQ(q.furthest_before(t).first, brute.furthest_before(t).first) << t;
        EXPECT_EQ(q.furthest_after(t).first, brute.furthest_after(t).first) << t;
      }
    }
  }
}

/** The closest closing pair by the plain search: the box-pair traversal of
 *  TreeQueries::closest (nearer child pair first, node pairs of at most kPlainBrute fixes each
 *  scanned s by s, e by e) measuring the exact distance of every pair its running best does not
 *  prune, keeping the first strictly closer one, started from (b, a). */
ClosingPair plain_closest(const TrackGeometry& g, const BoxTree& tree, std::int64_t b,
                          std::int64_t a) {
  constexpr std::int64_t kPlainBrute = 8;  // tree_queries.cpp's kBruteSize
  const std::int64_t n = g.size();
  ClosingPair best{g.distance_km(b, a), b, a};
  std::vector<std::pair<std::int64_t, std::int64_t>> stack{{1, 1}};
  while (!stack.empty()) {
    const auto [u, v] = stack.back();
    stack.pop_back();
    if (tree.count(u) == 0 || tree.count(v) == 0) continue;
    if (tree.first(u) > b || tree.last(v) < a) continue;
    if (g.lower_from_chord(min_chord_km(tree.box(u), tree.box(v))) >= best.gap_km) continue;
    const bool small_u = tree.count(u) <= kPlainBrute, small_v = tree.count(v) <= kPlainBrute;
    if (small_u && small_v) {
      for (std::int64_t s = tree.first(u); s <= std::min(b, tree.last(u)); ++s) {
        for (std::int64_t e = std::max(a, tree.first(v)); e <= std::min(n - 1, tree.last(v)); ++e) {
          if (g.lower_from_chord(chord_km(g.point(s), g.point(e))) >= best.gap_km) continue;
          const double d = g.distance_km(s, e);
          if (d < best.gap_km) best = {d, s, e};
        }
      }
      continue;
    }
    std::pair<std::int64_t, std::int64_t> c1{u, 2 * v}, c2{u, 2 * v + 1};
    if (!small_u && (small_v || tree.count(u) >= tree.count(v)))
      c1 = {2 * u, v}, c2 = {2 * u + 1, v};
    const auto lb = [&](std::pair<std::int64_t, std::int64_t> p) {
      return tree.count(p.first) == 0 || tree.count(p.second) == 0
                 ? std::numeric_limits<double>::infinity()
                 : min_chord_km(tree.box(p.first), tree.box(p.second));
    };
    if (lb(c1) <= lb(c2)) {
      stack.push_back(c2);
      stack.push_back(c1);
    } else {
      stack.push_back(c1);
      stack.push_back(c2);
    }
  }
  return best;
}

// closing() searches on chords and measures exactly only the pairs that may be closest, in
// batches; it must return the plain search's pair, not only its gap: the closing points of a
// solution are that pair. Tracks that fly the same loop three times over identical fixes make
// many equally close pairs (which one comes back is decided by the order alone), and a cluster
// of 60 coincident fixes gives more near-equal candidates than one batch holds.
TEST(XcSolver, ClosestPairIsThePlainSearchPair) {
  std::vector<std::pair<std::string, std::vector<geo::LatLon>>> tracks;
  for (const auto& [name, track] : test::synthetic_tracks(700)) tracks.emplace_back(name, track);
  std::vector<geo::LatLon> laps, cluster;
  for (int lap = 0; lap < 3; ++lap) {
    for (int i = 0; i < 120; ++i) {
      const double t = 2 * std::numbers::pi * i / 120;
      laps.push_back(
          {45.0 + 0.05 * std::sin(t), 6.0 + 0.07 * std::cos(t) + 0.03 * std::sin(3 * t)});
    }
  }
  for (int i = 0; i < 400; ++i) {
    const double t = i < 60 ? 0.0 : (i - 60) / 340.0;  // 60 fixes on one spot, then a loop
    cluster.push_back({46.0 + 0.1 * std::sin(2 * std::numbers::pi * t),
                       7.0 + 0.1 * (1 - std::cos(2 * std::numbers::pi * t))});
  }
  tracks.emplace_back("three identical laps", laps);
  tracks.emplace_back("60 coincident fixes", cluster);
  int ties = 0;
  for (geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
    for (const auto& [name, track] : tracks) {
      SCOPED_TRACE(name);
      TreeQueries q(track, m);
      const std::int64_t n = static_cast<std::int64_t>(track.size());
      std::mt19937 rng(11);
      std::uniform_int_distribution<std::int64_t> pick(0, n - 1);
      for (int k = 0; k < (m == geo::EarthModel::kFaiSphere ? 400 : 60); ++k) {
        std::int64_t b = pick(rng), a = pick(rng);
        if (b > a) std::swap(b, a);
        if (b == a) continue;
        const ClosingPair want = plain_closest(q.geometry(), q.tree(), b, a);
        const ClosingPair got = q.closing(b, a);
        EXPECT_EQ(got.gap_km, want.gap_km) << b << " " << a;
        EXPECT_EQ(got.start, want.start) << b << " " << a;
        EXPECT_EQ(got.finish, want.finish) << b << " " << a;
        // a tie: another pair as close as the one returned
        if (name == std::string("three identical laps") && want.start + 120 <= b &&
            q.geometry().distance_km(want.start + 120, want.finish) == want.gap_km) {
          ++ties;
        }
      }
    }
  }
  EXPECT_GT(ties, 20);  // the order decided between equally close pairs, and was kept
}

// The node bounds' closing gap (closing_lower) starts its closest-pair search from the pair of
// a coarser query (multiples of 256 fixes; on the sphere after its first 512 queries); the gap
// must be the minimum all the same: the exact
// closing gap on the sphere, the smallest chord-derived lower bound on WGS84, by brute force.
TEST(XcSolver, WarmStartedClosingGapIsTheMinimum) {
  for (geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
    for (const auto& [name, track] : test::synthetic_tracks(1100)) {
      SCOPED_TRACE(name);
      BruteQueries brute(track, m);
      TreeQueries q(track, m);
      const TrackGeometry& g = q.geometry();
      std::mt19937 rng(3);
      const std::int64_t n = static_cast<std::int64_t>(track.size());
      std::uniform_int_distribution<std::int64_t> pick(0, n - 1);
      // On the sphere the first kWarmAfter (512) distinct queries take the plain search, so
      // 2 400 are asked there, every one checked; on WGS84 60, each checked by enumeration.
      const bool sphere = m == geo::EarthModel::kFaiSphere;
      for (int k = 0; k < (sphere ? 2400 : 60); ++k) {
        std::int64_t b = pick(rng), a = pick(rng);
        if (b > a) std::swap(b, a);
        if (b == a) continue;
        double want = std::numeric_limits<double>::infinity();
        if (sphere) {
          want = brute.closing(b, a).gap_km;
        } else {
          for (std::int64_t s = 0; s <= b; ++s) {
            for (std::int64_t e = a; e < n; ++e) {
              want = std::min(want, g.lower_from_chord(chord_km(g.point(s), g.point(e))));
            }
          }
        }
        EXPECT_EQ(q.closing_lower(b, a), want) << b << " " << a;
      }
    }
  }
}

// A child node's closing gap may come from its parent's query (closing_lower_within): the
// parent's closest pair answers the child when it is a pair of the child too. Each query here
// is a random outer query, asked first, and an inner one inside it (b' <= b, a' >= a, as a
// split narrows a range); the inner gap must be the minimum by brute force whether or not
// the outer pair served.
TEST(XcSolver, ClosingGapWithinAnOuterQueryIsTheMinimum) {
  for (geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
    for (const auto& [name, track] : test::synthetic_tracks(500)) {
      SCOPED_TRACE(name);
      BruteQueries brute(track, m);
      TreeQueries q(track, m);
      const TrackGeometry& g = q.geometry();
      std::mt19937 rng(5);
      const std::int64_t n = static_cast<std::int64_t>(track.size());
      std::uniform_int_distribution<std::int64_t> pick(0, n - 1);
      const bool sphere = m == geo::EarthModel::kFaiSphere;
      for (int k = 0; k < (sphere ? 600 : 40); ++k) {
        std::int64_t ob = pick(rng), oa = pick(rng);
        if (ob > oa) std::swap(ob, oa);
        if (ob == oa) continue;
        std::uniform_int_distribution<std::int64_t> in_b(0, ob), in_a(oa, n - 1);
        const std::int64_t b = in_b(rng), a = in_a(rng);
        q.closing_lower(ob, oa);
        double want = std::numeric_limits<double>::infinity();
        if (sphere) {
          want = brute.closing(b, a).gap_km;
        } else {
          for (std::int64_t s = 0; s <= b; ++s) {
            for (std::int64_t e = a; e < n; ++e) {
              want = std::min(want, g.lower_from_chord(chord_km(g.point(s), g.point(e))));
            }
          }
        }
        EXPECT_EQ(q.closing_lower_within(b, a, ob, oa), want) << b << " " << a;
      }
    }
  }
}

/** The thinned free-flight DP as a plain scalar loop: f2[j] = max over i <= j of
 *  before[i] + d(i, j), f3[j] = max over i < j of f2[i] + d(i, j) or f2[j], the first maximum
 *  kept at each step, the end the first maximum of f3[j] + after[j]. */
DpTuple scalar_free_flight_dp(const TrackGeometry& g, const std::vector<double>& before,
                              const std::vector<double>& after, std::int64_t max_points) {
  const std::vector<std::int64_t> idx = thin_indices(g.size(), max_points);
  const std::size_t m = idx.size();
  std::vector<double> f2(m), f3(m);
  std::vector<std::size_t> a2(m), a3(m);
  for (std::size_t j = 0; j < m; ++j) {
    double b2 = -1, b3 = -1;
    std::size_t i2 = j, i3 = j;
    for (std::size_t i = 0; i <= j; ++i) {
      const double d = g.upper_from_chord(chord_km(g.point(idx[i]), g.point(idx[j])));
      if (before[idx[i]] + d > b2) b2 = before[idx[i]] + d, i2 = i;
      if (i < j && f2[i] + d > b3) b3 = f2[i] + d, i3 = i;
    }
    f2[j] = b2;
    a2[j] = i2;
    if (f2[j] > b3) b3 = f2[j], i3 = j;
    f3[j] = b3;
    a3[j] = i3;
  }
  DpTuple best;
  double top = -1;
  for (std::size_t j = 0; j < m; ++j) {
    const double v = f3[j] + after[idx[j]];
    if (v > top) top = v, best = {idx[a2[a3[j]]], idx[a3[j]], idx[j], v};
  }
  return best;
}

// The DP's distances are computed four (AVX2) or two (SSE2) lanes at a time; each lane must be
// the scalar arithmetic, so the seed is the scalar program's to the last bit (thinned sizes
// that are not multiples of the lanes exercise the scalar tail).
TEST(XcSolver, FreeFlightDpIsTheScalarProgram) {
  std::vector<std::pair<std::string, std::vector<geo::LatLon>>> tracks;
  for (const auto& [name, track] : test::synthetic_tracks(700)) tracks.emplace_back(name, track);
  for (const char* f : {"tri.igc", "freeflight-xcontest-66.46.igc"}) {
    auto track = test::peer_flight(f, 1000000);
    if (!track.empty()) tracks.emplace_back(f, std::move(track));
  }
  for (geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
    for (const auto& [name, track] : tracks) {
      SCOPED_TRACE(name);
      TreeQueries q(track, m);
      q.prepare_furthest_bounds();
      for (std::int64_t points : {600, 97, 30}) {
        const DpTuple got = free_flight_dp(q.geometry(), q.before_upper(), q.after_upper(), points);
        const DpTuple want =
            scalar_free_flight_dp(q.geometry(), q.before_upper(), q.after_upper(), points);
        EXPECT_EQ(got.t1, want.t1) << points;
        EXPECT_EQ(got.t2, want.t2) << points;
        EXPECT_EQ(got.t3, want.t3) << points;
        EXPECT_EQ(got.approx_km, want.approx_km) << points;
      }
    }
  }
}

/** The closed types' seeds as the thinned exhaustive search defines them, every candidate
 *  ranked, nothing skipped: per type, the first (i <= j <= k over the thinned fixes, in that
 *  order) whose rank (D - deduction) x multiplier is strictly the greatest; {-1, -1, -1} when
 *  none closes. seed_candidates skips what cannot beat its best so far and must agree. */
std::vector<std::array<std::int64_t, 3>> unpruned_closed_seeds(const TreeQueries& q,
                                                               const RuleSet& rules) {
  const TrackGeometry& g = q.geometry();
  const std::vector<std::int64_t> idx = thin_indices(g.size(), 110);
  const std::size_t m = idx.size();
  const auto d = [&](std::size_t i, std::size_t j) {
    return g.upper_from_chord(chord_km(g.point(idx[i]), g.point(idx[j])));
  };
  // gap(i, k) = min d(s, e) over s <= i, e >= k: each row's suffix minima, then prefix minima
  std::vector<double> gaps(m * m);
  for (std::size_t s = 0; s < m; ++s) {
    double v = std::numeric_limits<double>::infinity();
    for (std::size_t e = m; e-- > 0;) gaps[s * m + e] = v = std::min(v, d(s, e));
  }
  for (std::size_t s = 1; s < m; ++s) {
    for (std::size_t e = 0; e < m; ++e) {
      gaps[s * m + e] = std::min(gaps[s * m + e], gaps[(s - 1) * m + e]);
    }
  }
  const auto gap = [&](std::size_t i, std::size_t k) { return gaps[i * m + k]; };
  std::vector<std::array<std::int64_t, 3>> out;
  for (const FlightType& ty : rules.types) {
    if (ty.kind != FlightKind::kTriangle && ty.kind != FlightKind::kOutAndReturn2) continue;
    double best = 0;
    std::array<std::int64_t, 3> arg{-1, -1, -1};
    const auto rank = [&](double dist, double g_km) {
      const Closing c = close_flight(rules, ty, dist, g_km);
      return c.closed ? (dist - c.penalty_km) * ty.multiplier : -1.0;
    };
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = i; k < m; ++k) {
        const double gk = gap(i, k);
        if (ty.kind == FlightKind::kOutAndReturn2) {
          const double dist = 2 * d(i, k);
          const double s = dist >= ty.min_distance_km ? rank(dist, gk) : -1;
          if (s > best) best = s, arg = {idx[i], idx[k], 0};
          continue;
        }
        for (std::size_t j = i; j <= k; ++j) {
          const double a = d(i, j), b = d(j, k), c = d(k, i);
          const double p = a + b + c;
          const double dist = p - 6 * ty.cylinder_radius_km;
          if (p <= 0 || dist < ty.min_distance_km) continue;
          if (ty.min_leg_fraction > 0 && std::min({a, b, c}) < ty.min_leg_fraction * p) continue;
          if (ty.max_leg_fraction > 0 && std::max({a, b, c}) > ty.max_leg_fraction * p) continue;
          const double s = rank(dist, gk);
          if (s > best) best = s, arg = {idx[i], idx[j], idx[k]};
        }
      }
    }
    out.push_back(arg);
  }
  return out;
}

TEST(XcSolver, SeedsAreThoseOfTheUnprunedThinnedSearch) {
  std::vector<std::pair<std::string, std::vector<geo::LatLon>>> tracks;
  for (const auto& [name, track] : test::synthetic_tracks(400)) tracks.emplace_back(name, track);
  for (const char* f : {"tri.igc", "flat-xcontest-8.01.igc"}) {
    auto track = test::peer_flight(f, 1000000);  // the whole flight
    if (!track.empty()) tracks.emplace_back(f, std::move(track));
  }
  int found = 0;
  for (const std::string& r : builtin_rule_names()) {
    const RuleSet rules = load_rules(r);
    for (const auto& [name, track] : tracks) {
      SCOPED_TRACE(name + " / " + r);
      TreeQueries q(track, rules.earth);
      q.prepare_furthest_bounds();
      std::vector<std::array<std::int64_t, 3>> got;
      for (const Seed& sd : seed_candidates(q, rules)) {
        if (sd.family != kFamilyTriple || sd.mask != (1u << rules.types.size()) - 1) {
          got.push_back({sd.i0, sd.i1, sd.i2});
        }
      }
      std::vector<std::array<std::int64_t, 3>> want;
      for (const auto& a : unpruned_closed_seeds(q, rules)) {
        if (a[0] >= 0) want.push_back(a), ++found;
      }
      EXPECT_EQ(got, want);
    }
  }
  EXPECT_GT(found, 20);  // the comparisons are of real seeds, not of "none"
}

TEST(XcSolver, ChordBoundsEncloseExactDistances) {
  // upper_from_chord / lower_from_chord bracket haversine and Karney on random pairs from
  // metres to 2000 km, at latitudes from the equator to 80 degrees.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> lat(-80, 80), lon(-180, 180), dist(0, 1);
  for (geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
    for (int k = 0; k < 2000; ++k) {
      const geo::LatLon a{lat(rng), lon(rng)};
      const double scale = std::pow(10.0, -3 + 6 * dist(rng)) / 111.0;  // 1 m .. 1000 km
      const geo::LatLon b{std::clamp(a.lat_deg + scale * (dist(rng) - 0.5), -89.0, 89.0),
                          a.lon_deg + scale * (dist(rng) - 0.5)};
      const TrackGeometry g({a, b}, m);
      const double c = chord_km(g.point(0), g.point(1));
      const double d = g.distance_km(0, 1);
      EXPECT_LE(d, g.upper_from_chord(c)) << a.lat_deg << "," << a.lon_deg;
      EXPECT_GE(d, g.lower_from_chord(c)) << a.lat_deg << "," << a.lon_deg;
      EXPECT_LE(g.upper_from_chord(c) - d, 2e-5 * d + 1e-6);  // and they are tight
    }
  }
}

/** The largest sum of rounded open-distance legs (in the score's order, before the final
 *  rounding) over every t1 <= t2 <= t3, by enumeration with brute-force queries. */
double brute_open_sum(const RuleSet& rules, const FlightType& ty, BruteQueries& q) {
  const std::int64_t n = q.size();
  const double r = ty.cylinder_radius_km;
  const auto leg = [&](double km, double cut) {
    return std::max(0.0, round_to(km, rules.leg_decimals) - cut);
  };
  double best = 0;
  for (std::int64_t a = 0; a < n; ++a) {
    const double l0 = leg(q.furthest_before(a).first, r);
    for (std::int64_t b = a; b < n; ++b) {
      const double l01 = l0 + leg(q.distance_km(a, b), 2 * r);
      for (std::int64_t c = b; c < n; ++c) {
        const double sum =
            l01 + leg(q.distance_km(b, c), 2 * r) + leg(q.furthest_after(c).first, r);
        best = std::max(best, sum);
      }
    }
  }
  return best;
}

// The rounding ceiling (free_flight_ceiling_km) against enumeration: never below the best sum of
// rounded legs (sound: the search closes a type on it), and equal to it but for the rare pair
// whose upper_from_chord margin crosses a rounding boundary (tight: it does close proofs).
TEST(XcSolver, RoundingCeilingBoundsEveryOpenDistance) {
  int cases = 0, equal = 0;
  for (const std::size_t n : {24u, 48u}) {
    for (const auto& [name, track] : test::synthetic_tracks(n)) {
      for (const std::string& rn : builtin_rule_names()) {
        const RuleSet rules = load_rules(rn);
        BruteQueries brute(track, rules.earth);
        TreeQueries tq(track, rules.earth);
        tq.prepare_furthest_bounds();
        for (const FlightType& ty : rules.types) {
          if (ty.kind != FlightKind::kOpenDistance) continue;
          SCOPED_TRACE(std::string(name) + " / " + rn + " / " + ty.code);
          const double want = brute_open_sum(rules, ty, brute);
          const double got =
              free_flight_ceiling_km(tq.geometry(), tq.before_upper(), tq.after_upper(),
                                     rules.leg_decimals, ty.cylinder_radius_km);
          EXPECT_GE(got, want);
          EXPECT_LE(got, want + 4 * std::pow(10.0, -rules.leg_decimals) + 1e-9);
          ++cases;
          equal += got == want;
        }
      }
    }
  }
  ASSERT_GT(cases, 20);
  EXPECT_GE(equal, cases * 9 / 10) << equal << " of " << cases << " tight";
}

// A straight glide, the case the ceiling is for (src/xc/README.md §Algorithm): every placement
// of the turnpoints has the same unrounded length, so the node bounds alone keep nearly every
// triple open (C(n, 3) nodes). With the ceiling the proof ends early, with the oracle's score.
TEST(XcSolver, StraightGlideProofEndsAtTheRoundingCeiling) {
  std::vector<geo::LatLon> glide;
  const std::size_t n = 200;
  for (std::size_t i = 0; i < n; ++i) {
    // 9.7 m a fix northward, with a few metres of sideways wander
    glide.push_back({45.0 + 8.73e-5 * static_cast<double>(i),
                     6.0 + 2e-5 * std::sin(0.37 * static_cast<double>(i))});
  }
  const RuleSet rules = load_rules("xcontest");
  BruteQueries brute(glide, rules.earth);
  const std::vector<CandidateScore> want = test::oracle_best(rules, brute);
  Solver solver(glide, rules);
  SolverOptions o;
  o.prove_all_types = true;
  const SolverResult got = solver.solve(o);
  ASSERT_EQ(got.status, SolveStatus::kOptimal);
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    EXPECT_EQ(got.types[t].found, want[t].valid) << rules.types[t].code;
    if (want[t].valid) {
      EXPECT_EQ(got.types[t].best.score, want[t].score) << rules.types[t].code;
    }
  }
  const std::int64_t triples = static_cast<std::int64_t>(n * (n - 1) * (n - 2) / 6);
  EXPECT_LT(got.nodes, triples / 20) << "the proof enumerated the glide";
}

TEST(XcSolver, NodeLimitStopsWithAnUpperBound) {
  const auto tracks = test::synthetic_tracks(400);
  const RuleSet rules = load_rules("xcontest");
  Solver solver(tracks[2].second, rules);  // the random walk needs a real search
  SolverOptions o;
  o.max_nodes = 3;
  o.prove_all_types = true;
  const SolverResult r = solver.solve(o);
  EXPECT_EQ(r.status, SolveStatus::kLimit);
  EXPECT_LE(r.nodes, 3);
  test::expect_independent(rules, tracks[2].second, r);
  Solver full(tracks[2].second, rules);
  SolverOptions all;
  all.prove_all_types = true;
  const SolverResult f = full.solve(all);
  ASSERT_EQ(f.status, SolveStatus::kOptimal);
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    // the stopped search's bound is a true bound and its solution no better than the optimum
    EXPECT_GE(r.types[t].upper_bound + 1e-9, f.types[t].best.score);
    if (r.types[t].found) {
      EXPECT_LE(r.types[t].best.score, f.types[t].best.score);
    }
  }
  EXPECT_GE(r.upper_bound, f.upper_bound - 1e-9);
}

TEST(XcSolver, QueueMemoryLimitStopsWithAnUpperBound) {
  const auto tracks = test::synthetic_tracks(400);
  const RuleSet rules = load_rules("xcontest");
  SolverOptions o;
  o.prove_all_types = true;
  o.max_queue_bytes = 256;  // a handful of open nodes
  Solver solver(tracks[2].second, rules);
  const SolverResult r = solver.solve(o);
  EXPECT_EQ(r.status, SolveStatus::kLimit);
  test::expect_independent(rules, tracks[2].second, r);
  SolverOptions all;
  all.prove_all_types = true;
  Solver full(tracks[2].second, rules);
  const SolverResult f = full.solve(all);
  ASSERT_EQ(f.status, SolveStatus::kOptimal);
  EXPECT_GE(r.upper_bound, f.upper_bound - 1e-9);
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    if (r.types[t].found) {
      EXPECT_LE(r.types[t].best.score, f.types[t].best.score);
    }
  }
}

TEST(XcSolver, TraceIsBoundedAndDeterministic) {
  const auto tracks = test::synthetic_tracks(500);
  const RuleSet rules = load_rules("ffvl");
  SolverOptions o;
  o.trace = true;
  o.trace_max_nodes = 100;
  o.prove_all_types = true;
  Solver a(tracks[2].second, rules), b(tracks[2].second, rules);
  const SolverResult ra = a.solve(o), rb = b.solve(o);
  EXPECT_LE(ra.trace_nodes.size(), 100u);
  EXPECT_FALSE(ra.trace_nodes.empty());
  ASSERT_EQ(ra.trace_nodes.size(), rb.trace_nodes.size());
  for (std::size_t i = 0; i < ra.trace_nodes.size(); ++i) {
    EXPECT_EQ(ra.trace_nodes[i].bound, rb.trace_nodes[i].bound);
    EXPECT_EQ(ra.trace_nodes[i].outcome, rb.trace_nodes[i].outcome);
  }
  EXPECT_EQ(ra.nodes, rb.nodes);
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    EXPECT_EQ(ra.types[t].best.score, rb.types[t].best.score);
  }
}

#endif  // OPTILINE_XC_SLOW

}  // namespace
}  // namespace optiline::xc
