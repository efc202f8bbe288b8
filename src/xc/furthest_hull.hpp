#pragma once
/** The per-fix furthest chords of the open-distance bound (TreeQueries::prepare_furthest_bounds)
 *  from the convex hull of the fixes seen so far instead of a tree search per fix: the same
 *  squared chords, bit for bit (src/xc/README.md §Algorithm, "Furthest chords from the hull"). */
#include <cstdint>
#include <vector>

#include "xc/box_tree.hpp"

namespace optiline::xc {

/** For every fix t, the largest squared chord (dx^2 + dy^2 + dz^2 of the 3-D points, km^2, as
 *  the tree search computes it) to a fix in [0, t] (`forward`) or in [t, n-1] (else), from a
 *  candidate set that holds the hull of those fixes projected on the flight's tangent plane:
 *  `chord2[t]`, a fix at that chord `arg[t]`, and `tied[t]` where another fix at other
 *  coordinates has a chord of the same root (which of them the tree search returns depends on
 *  its visit order, so the caller asks the tree there). Returns false, with the vectors
 *  unspecified, where the hull argument does not hold (fewer than 64 fixes, a track more than
 *  500 km from its centre) or the candidates stay too many (a track that keeps a thousand fixes
 *  near the hull's vertices): the caller then uses the tree search. */
bool furthest_chords_by_hull(const TrackGeometry& g, bool forward, std::vector<double>& chord2,
                             std::vector<std::int64_t>& arg, std::vector<char>& tied);

}  // namespace optiline::xc
