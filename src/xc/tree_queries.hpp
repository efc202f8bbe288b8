#pragma once
/** The track queries of the XC search answered from the box tree (furthest fix before/after a
 *  fix, closest closing pair of a prefix and a suffix), memoised, plus the per-fix and per-node
 *  furthest-distance bounds the open-distance bound reads. Exposed so tests can check them
 *  against brute force. */
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geo/earth.hpp"
#include "xc/box_tree.hpp"
#include "xc/candidate.hpp"

namespace optiline::xc {

/** Track queries from the box tree (candidate.hpp's TrackQueries), memoised. */
class TreeQueries final : public TrackQueries {
 public:
  /** Builds the 3-D points and the box tree of `track` under `model`. */
  TreeQueries(std::vector<geo::LatLon> track, geo::EarthModel model);

  std::int64_t size() const override { return g_.size(); }
  geo::LatLon latlon(std::int64_t i) const override { return g_.latlon(i); }
  double distance_km(geo::LatLon a, geo::LatLon b) override { return g_.distance_km(a, b); }
  double distance_km(std::int64_t i, std::int64_t j) override { return g_.distance_km(i, j); }
  std::pair<double, std::int64_t> furthest_before(std::int64_t t) override;
  std::pair<double, std::int64_t> furthest_after(std::int64_t t) override;
  ClosingPair closing(std::int64_t b, std::int64_t a) override;
  /** A lower bound on closing(b, a).gap_km, cheaper on WGS84 (chords only), km. */
  double closing_lower(std::int64_t b, std::int64_t a) noexcept;
  /** closing_lower(b, a), answered without a search when the query (outer_b, outer_a), whose
   *  pairs include this one's (outer_b >= b, outer_a <= a), was asked and its closest pair is
   *  one of this query's. */
  double closing_lower_within(std::int64_t b, std::int64_t a, std::int64_t outer_b,
                              std::int64_t outer_a) noexcept;

  /** How prepare_furthest_bounds finds each fix's furthest chords. */
  enum class FurthestMethod {
    kHull,  ///< from the hull of candidates where it applies (furthest_hull.hpp), else kTree
    kTree,  ///< a tree search per fix (the reference the tests compare kHull with)
  };
  /** Per-fix upper bounds on the furthest distance before/after each fix, and their maxima
   *  over every tree node (so the open-distance bound of a range is one lookup). Both methods
   *  give the same doubles and the same boxes. */
  void prepare_furthest_bounds(FurthestMethod method = FurthestMethod::kHull);

  /** Box of the points the furthest-start bound of node k's fixes was measured from. */
  const Box3& start_box(std::int64_t k) const noexcept { return start_box_[k]; }
  /** Box of the points the furthest-finish bound of node k's fixes was measured to. */
  const Box3& end_box(std::int64_t k) const noexcept { return end_box_[k]; }

  /** The fixes as 3-D points with exact distances. */
  const TrackGeometry& geometry() const noexcept { return g_; }
  /** The box tree over fix index ranges. */
  const BoxTree& tree() const noexcept { return tree_; }
  /** Per fix: upper bound on the furthest distance to an earlier fix, km. */
  const std::vector<double>& before_upper() const noexcept { return fb_ub_; }
  /** Per fix: upper bound on the furthest distance to a later fix, km. */
  const std::vector<double>& after_upper() const noexcept { return fe_ub_; }
  /** before_upper maximised over tree node k's fixes, km. */
  double node_before_upper(std::int64_t k) const noexcept { return node_fb_[k]; }
  /** after_upper maximised over tree node k's fixes, km. */
  double node_after_upper(std::int64_t k) const noexcept { return node_fe_[k]; }

 private:
  struct NodePair {
    std::int64_t u, v;
    double lb2;  // min_chord_km(box(u), box(v)), squared
  };

  // Furthest fix from fix t within [lo, hi]: depth-first over the tree, children in order of
  // their bound, pruned by the best so far (seeded with fix `warm`, which must lie in range).
  // kExact: exact distances (returns km); otherwise chords (returns the chord, km).
  template <bool kExact>
  std::pair<double, std::int64_t> furthest(std::int64_t t, std::int64_t lo, std::int64_t hi,
                                           std::int64_t warm) const;
  // furthest<false>, with cheaper arithmetic and the same answer (tree_queries.cpp).
  std::pair<double, std::int64_t> furthest_chord(std::int64_t t, std::int64_t lo, std::int64_t hi,
                                                 std::int64_t warm) const;

  // Closest pair s in [0, b], e in [a, n-1] (b < a): depth-first over pairs of tree nodes,
  // pruned by the smallest chord between their boxes. kExact: exact distances; otherwise a
  // chord-derived lower bound.
  // `start`: a pair with s <= b and e >= a and its gap (exact or chord-derived as kExact), the
  // best to beat; the search keeps the first pair strictly closer than the best so far.
  template <bool kExact>
  ClosingPair closest(std::int64_t b, std::int64_t a, ClosingPair start) const;
  // closest() started from the closest pair of the query coarsened to multiples of `unit`
  // (memoised in coarse_pairs_, itself started from a coarser one): the same gap, found sooner.
  template <bool kExact>
  ClosingPair warm_closest(std::int64_t b, std::int64_t a, std::int64_t unit);
  static constexpr std::int64_t kWarmUnit = 256;  // coarsening factor per level
  static constexpr std::size_t kWarmAfter = 512;  // closing_lower's plain queries first

  TrackGeometry g_;
  BoxTree tree_;
  std::vector<std::pair<double, std::int64_t>> fb_, fe_;
  std::vector<double> fb_ub_, fe_ub_, node_fb_, node_fe_;
  std::vector<Box3> start_box_, end_box_;
  std::unordered_map<std::uint64_t, ClosingPair> closing_exact_;
  std::unordered_map<std::uint64_t, ClosingPair> closing_lb_;    // closing_lower's, with a pair
  std::unordered_map<std::uint64_t, ClosingPair> coarse_pairs_;  // warm_closest's coarse queries
  mutable std::vector<NodePair> pair_stack_;
  // closest<true>'s pairs that may be the closest, in the order its search meets them.
  struct Candidate {
    std::int64_t s, e;
    double lower_km;  // lower_from_chord of the pair's chord
  };
  mutable std::vector<Candidate> candidates_;
};

}  // namespace optiline::xc
