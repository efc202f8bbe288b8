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

/** An upper bound on the sum of the rounded legs (before the final rounding) of every open
 *  distance over the whole track: the same dynamic program over every fix, each leg through the
 *  score's own per-leg rounding (`leg_decimals`) and cylinder cut (`cylinder_radius_km`: the
 *  start and finish legs lose it once, the middle legs twice), from upper bounds on the
 *  distances (`before_km` / `after_km` per fix, upper_from_chord between turnpoints). O(n^2);
 *  src/xc/README.md §Algorithm, "the rounding ceiling". */
double free_flight_ceiling_km(const TrackGeometry& geometry, const std::vector<double>& before_km,
                              const std::vector<double>& after_km, int leg_decimals,
                              double cylinder_radius_km);

/** The fix indices a thinned search keeps: evenly spaced, first and last included. */
std::vector<std::int64_t> thin_indices(std::int64_t n, std::int64_t max_points);

}  // namespace optiline::xc
