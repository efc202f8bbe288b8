#pragma once
/** Upper bounds on the score of every candidate inside a branch-and-bound node, one function
 *  per flight kind (the admissibility argument opens node_bounds.cpp). */
#include <cstdint>
#include <vector>

#include "xc/rules.hpp"
#include "xc/search_node.hpp"
#include "xc/tree_queries.hpp"

namespace optiline::xc {

/** Bounds of the nodes of one search (one track, one rule set). */
class NodeBounds {
 public:
  /** Bounds over the boxes of `q`'s tree for the types of `rules`. */
  NodeBounds(TreeQueries& q, const RuleSet& rules);

  /** Sets n.alive to the types of n.alive whose bound beats floors[t] (points) and n.key to the
   *  best such bound; returns n.key (0: nothing in the node can beat its floor). `parent`: the
   *  node n was split from, if any (its closing gap may answer n's). */
  double bound(BBNode& n, const std::vector<double>& floors,
               const BBNode* parent = nullptr) noexcept;

  /** Tests: bounds built after this call use the SSE2 corner bounds even where the processor
   *  has AVX2 (the two give the same doubles; tests/xc/node_bounds_test.cpp compares them). */
  static void force_sse2(bool on) noexcept { force_sse2_ = on; }

  /** Upper bound on d(t1, t2) + d(t2, t3) over the node's first three boxes, before rounding,
   *  km. */
  double shared_vertex_bound(const BBNode& n) const noexcept;
  /** Upper bound on the open distance start..t1..t2..t3..finish over the node, before
   *  rounding, km. */
  double corner_path_bound(const BBNode& n) const noexcept;

 private:
  struct Chords;  // the node's box-to-box chord bounds, each computed on first use

  double open_distance(const FlightType& ty, const BBNode& n, Chords& c,
                       double floor) const noexcept;
  double triangle(const FlightType& ty, Chords& c) const noexcept;
  double out_and_return2(const FlightType& ty, Chords& c) const noexcept;
  double out_and_return1(const FlightType& ty, const BBNode& n) const noexcept;

  double closed_bound(const FlightType& ty, double d, double gap) const noexcept;
  double gap(const BBNode& n, const BBNode* parent, int last) const noexcept;
  bool may_beat_closed(const FlightType& ty, double d, double floor) const noexcept;
#if defined(__SSE2__)
  double shared_vertex_sse2(const BBNode& n) const noexcept;
  double corner_path_sse2(const BBNode& n) const noexcept;
  // The halves of the corner path, per corner j of the middle box. Left (ra = r[0], rb = r[1]):
  // the best start_box(ra) -> corner of ra -> corner j of rb; right (ra = r[1], rb = r[2]): the
  // best corner j of ra -> corner of rb -> end_box(rb). A child shares one half with its parent
  // (the split moved one range), so the halves are kept by their ranges (direct-mapped) and
  // computed once. (Keeping the shared-vertex bound's halves too cost more than it saved.)
  struct HalfPath {
    std::int32_t ra = 0, rb = 0;  // 0: empty (tree nodes are numbered from 1)
    alignas(16) double path[8];
  };
  static constexpr std::uint32_t kHalfPathSlots = 1024;  // a power of two
  using HalfPaths = std::vector<HalfPath>;
  const double* half_path_sse2(HalfPaths& cache, std::int32_t ra, std::int32_t rb,
                               bool left) const noexcept;
  mutable HalfPaths left_paths_ = HalfPaths(kHalfPathSlots);
  mutable HalfPaths right_paths_ = HalfPaths(kHalfPathSlots);
#endif
  double R(double km) const noexcept { return round_to(km, rules_.leg_decimals); }
  double F(double km) const noexcept { return round_to(km, rules_.final_decimals); }

  TreeQueries& q_;
  const TrackGeometry& g_;
  const BoxTree& tree_;
  const RuleSet& rules_;
  static bool force_sse2_;
  bool avx2_ = false;  // the corner bounds four corners at a time (node_bounds.cpp)
  double half_unit_;   // half the leg rounding unit, padded: round_to(x) <= x + half_unit_
  // FAI out-and-return: the largest distance from the lat/lon midpoint of a start/finish pair
  // to their 3-D midpoint, per squared gap (km / km^2), over this track; -1 where it has no
  // bound (node_bounds.cpp).
  double mid_offset_per_gap2_ = -1;
};

}  // namespace optiline::xc
