#pragma once
/** The first incumbents of the XC branch and bound (Palkovsky 2010, section 4: "a good initial
 *  solution makes the bound effective from the first node"): the thinned free-flight DP for
 *  open types (and triangles on the same turnpoints), then a thinned exhaustive search for
 *  closed types. Returns candidates; the search scores them exactly. */
#include <cstdint>
#include <vector>

#include "xc/rules.hpp"
#include "xc/search_node.hpp"
#include "xc/tree_queries.hpp"

namespace optiline::xc {

/** A candidate to score exactly for the types in `mask` of `family`. */
struct Seed {
  std::uint8_t family = kFamilyTriple;
  std::uint16_t mask = 0;               ///< bit t: score it as type t
  std::int64_t i0 = 0, i1 = 0, i2 = 0;  ///< fixes (OAR2: i0, i1)
};

/** The seeds, in the order they are to be scored (the DP's first, then one per closed type).
 *  `q.prepare_furthest_bounds()` must have run when the rules have an open type. */
std::vector<Seed> seed_candidates(const TreeQueries& q, const RuleSet& rules);

}  // namespace optiline::xc
