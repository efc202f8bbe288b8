// The per-fix furthest chords from the hull of candidates (src/xc/furthest_hull.hpp) against
// brute force and against the tree search they replace: the same squared chords, a fix at
// them, ties flagged where fixes at other coordinates share the chord's root, and the same
// bounds and boxes out of TreeQueries::prepare_furthest_bounds either way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "oracle.hpp"
#include "xc/flight_detect.hpp"
#include "xc/furthest_hull.hpp"
#include "xc/igc_parser.hpp"
#include "xc/tree_queries.hpp"

namespace optiline::xc {
namespace {

using Method = TreeQueries::FurthestMethod;

double chord2(const Vec3& a, const Vec3& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

/** Tracks for the comparisons: the oracle's synthetic shapes, a 2 000-fix random walk with
 *  repeated positions, and tracks mirrored about a meridian (exact ties). */
std::vector<std::pair<std::string, std::vector<geo::LatLon>>> tracks() {
  std::vector<std::pair<std::string, std::vector<geo::LatLon>>> out;
  for (auto& [name, t] : test::synthetic_tracks(700)) out.emplace_back(name, std::move(t));
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> step(0.0, 0.002);
  std::vector<geo::LatLon> walk{{46.0, 7.0}};
  for (int i = 1; i < 2000; ++i) {
    geo::LatLon p = walk.back();
    if (i % 7 != 0) p = {p.lat_deg + step(rng), p.lon_deg + step(rng)};  // every 7th repeats
    walk.push_back(p);
  }
  out.emplace_back("random walk with repeats", std::move(walk));
  // Symmetric about the meridian 0: cos(-l) = cos(l) and sin(-l) = -sin(l) exactly, so a fix on
  // the meridian is at exactly the same chord from a fix and its mirror image.
  std::vector<geo::LatLon> mirror;
  for (int i = 0; i < 300; ++i) {
    const double a = 0.01 * i, r = 0.05 + 0.0005 * i;
    mirror.push_back({45 + r * std::cos(a), r * std::sin(a)});
    mirror.push_back({45 + r * std::cos(a), -r * std::sin(a)});
    mirror.push_back({45 - 0.001 * i, 0.0});
  }
  out.emplace_back("mirrored about a meridian", std::move(mirror));
  return out;
}

TEST(FurthestHull, ChordsAreTheBruteForceMaxima) {
  int tied = 0, compared = 0;
  for (const auto& [name, track] : tracks()) {
    for (const geo::EarthModel m : {geo::EarthModel::kFaiSphere, geo::EarthModel::kWgs84}) {
      SCOPED_TRACE(name);
      const TrackGeometry g(track, m);
      const std::int64_t n = g.size();
      for (const bool forward : {true, false}) {
        std::vector<double> chord2s;
        std::vector<std::int64_t> args;
        std::vector<char> ties;
        ASSERT_TRUE(furthest_chords_by_hull(g, forward, chord2s, args, ties));
        for (std::int64_t t = 0; t < n; ++t) {
          const std::int64_t lo = forward ? 0 : t, hi = forward ? t : n - 1;
          double best = 0;
          for (std::int64_t i = lo; i <= hi; ++i) {
            best = std::max(best, chord2(g.point(t), g.point(i)));
          }
          const std::int64_t arg = args[static_cast<std::size_t>(t)];
          bool other = false;  // another position with the same root of its chord
          for (std::int64_t i = lo; i <= hi; ++i) {
            const Vec3 &a = g.point(i), &b = g.point(arg);
            const bool same = a.x == b.x && a.y == b.y && a.z == b.z;
            if (!same && std::sqrt(chord2(g.point(t), a)) == std::sqrt(best)) other = true;
          }
          ASSERT_EQ(chord2s[static_cast<std::size_t>(t)], best)
              << "fix " << t << (forward ? " forward" : " backward");
          ASSERT_GE(arg, lo);
          ASSERT_LE(arg, hi);
          ASSERT_EQ(chord2(g.point(t), g.point(arg)), best) << "fix " << t;
          ASSERT_EQ(ties[static_cast<std::size_t>(t)] != 0, other) << "fix " << t;
          tied += ties[static_cast<std::size_t>(t)];
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(tied, 100);  // the mirrored track does exercise ties
  EXPECT_GT(compared, 20000);
}

/** prepare_furthest_bounds by both methods: every bound and box equal, bit for bit. */
void expect_same_bounds(const std::vector<geo::LatLon>& track, geo::EarthModel m) {
  TreeQueries hull(track, m), tree(track, m);
  hull.prepare_furthest_bounds(Method::kHull);
  tree.prepare_furthest_bounds(Method::kTree);
  ASSERT_EQ(hull.before_upper(), tree.before_upper());
  ASSERT_EQ(hull.after_upper(), tree.after_upper());
  for (std::int64_t k = 1; k < tree.tree().slots(); ++k) {
    ASSERT_EQ(hull.node_before_upper(k), tree.node_before_upper(k)) << "node " << k;
    ASSERT_EQ(hull.node_after_upper(k), tree.node_after_upper(k)) << "node " << k;
    ASSERT_EQ(std::memcmp(&hull.start_box(k), &tree.start_box(k), sizeof(Box3)), 0) << k;
    ASSERT_EQ(std::memcmp(&hull.end_box(k), &tree.end_box(k), sizeof(Box3)), 0) << k;
  }
}

TEST(FurthestHull, BoundsAndBoxesAreTheTreeSearchs) {
  for (const auto& [name, track] : tracks()) {
    SCOPED_TRACE(name);
    expect_same_bounds(track, geo::EarthModel::kFaiSphere);
    expect_same_bounds(track, geo::EarthModel::kWgs84);
  }
  for (const char* f : {"flat-xcontest-100.59.igc", "dup-fixes.igc", "line.igc"}) {
    SCOPED_TRACE(f);
    const std::vector<geo::LatLon> track = test::peer_flight(f);
    if (track.empty()) continue;
    expect_same_bounds(track, geo::EarthModel::kFaiSphere);
    expect_same_bounds(track, geo::EarthModel::kWgs84);
  }
}

TEST(FurthestHull, LeavesToTheTreeWhereTheArgumentDoesNotHold) {
  // Too few fixes; a track more than 500 km from its centre; 3 000 fixes on one meridian (a
  // hull of two points certifies nothing, so the candidates pass the cap).
  const auto line = [](int n, double step_deg) {
    std::vector<geo::LatLon> t;
    for (int i = 0; i < n; ++i) t.push_back({40 + step_deg * i, 5.0});
    return t;
  };
  std::vector<double> chord2s;
  std::vector<std::int64_t> args;
  std::vector<char> ties;
  for (const auto& [why, track] :
       {std::pair{"63 fixes", line(63, 0.01)}, std::pair{"1 100 km long", line(500, 0.02)},
        std::pair{"on one meridian", line(3000, 0.001)}}) {
    SCOPED_TRACE(why);
    const TrackGeometry g(track, geo::EarthModel::kFaiSphere);
    EXPECT_FALSE(furthest_chords_by_hull(g, true, chord2s, args, ties));
    expect_same_bounds(track, geo::EarthModel::kFaiSphere);
  }
}

}  // namespace
}  // namespace optiline::xc
