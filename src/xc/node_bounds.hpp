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
   *  best such bound; returns n.key (0: nothing in the node can beat its floor). */
  double bound(BBNode& n, const std::vector<double>& floors) noexcept;

 private:
  struct Chords;  // the node's box-to-box chord bounds, each computed on first use

  double open_distance(const FlightType& ty, const BBNode& n, Chords& c,
                       double floor) const noexcept;
  double triangle(const FlightType& ty, Chords& c) const noexcept;
  double out_and_return2(const FlightType& ty, Chords& c) const noexcept;
  double out_and_return1(const FlightType& ty, const BBNode& n) const noexcept;

  double closed_bound(const FlightType& ty, double d, double gap) const noexcept;
  double shared_vertex_bound(const Box3& a, const Box3& m, const Box3& b) const noexcept;
  double corner_path_bound(const BBNode& n) const noexcept;
#if defined(__SSE2__)
  double shared_vertex_sse2(const Box3& a, const Box3& m, const Box3& b) const noexcept;
  double corner_path_sse2(const Box3& sb, const Box3& b0, const Box3& b1, const Box3& b2,
                          const Box3& eb) const noexcept;
#endif
  double R(double km) const noexcept { return round_to(km, rules_.leg_decimals); }
  double F(double km) const noexcept { return round_to(km, rules_.final_decimals); }

  TreeQueries& q_;
  const TrackGeometry& g_;
  const BoxTree& tree_;
  const RuleSet& rules_;
  double half_unit_;  // half the leg rounding unit, padded: round_to(x) <= x + half_unit_
  // FAI out-and-return: the largest distance from the lat/lon midpoint of a start/finish pair
  // to their 3-D midpoint, per squared gap (km / km^2), over this track; -1 where it has no
  // bound (node_bounds.cpp).
  double mid_offset_per_gap2_ = -1;
};

}  // namespace optiline::xc
