#pragma once
/** The first incumbent of the XC branch and bound (Palkovsky 2010, section 4: "a good initial
 *  solution makes the bound effective from the first node"): the best open distance over a
 *  thinned track by dynamic programming, O(m^2) for m kept fixes. */
#include <cstdint>
#include <vector>

#include "xc/box_tree.hpp"

namespace optiline::xc {

/** Turnpoints of the best thinned open distance and its approximate length. */
struct DpTuple {
  std::int64_t t1 = 0, t2 = 0, t3 = 0;
  double approx_km = 0;  ///< length with chord-derived distances, km
};

/** Best start..t1..t2..t3..finish over every `stride`-th fix (plus the last), where
 *  `before_km[t]` / `after_km[t]` are the furthest distances before / after fix t. */
DpTuple free_flight_dp(const TrackGeometry& geometry, const std::vector<double>& before_km,
                       const std::vector<double>& after_km, std::int64_t max_points);

/** The fix indices a thinned search keeps: evenly spaced, first and last included. */
std::vector<std::int64_t> thin_indices(std::int64_t n, std::int64_t max_points);

}  // namespace optiline::xc
