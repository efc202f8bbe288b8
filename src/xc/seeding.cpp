// Seeds of the XC search (seeding.hpp).
#include "xc/seeding.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "xc/candidate.hpp"
#include "xc/free_flight_dp.hpp"

namespace optiline::xc {
namespace {
// Thinned sizes: the DP is O(m^2) (600 fixes: 360 000 steps), the exhaustive closed search
// O(m^3 / 6) (110 fixes: about 220 000 triples per type), each small beside the search itself.
constexpr std::int64_t kDpPoints = 600;
constexpr std::int64_t kSeedPoints = 110;
}  // namespace

std::vector<Seed> seed_candidates(const TreeQueries& q, const RuleSet& rules) {
  std::vector<Seed> seeds;
  const TrackGeometry& g = q.geometry();
  const std::int64_t n = g.size();
  const std::uint16_t all = static_cast<std::uint16_t>((1u << rules.types.size()) - 1);
  const bool has_open =
      std::any_of(rules.types.begin(), rules.types.end(),
                  [](const FlightType& t) { return t.kind == FlightKind::kOpenDistance; });
  if (has_open) {
    const DpTuple dp = free_flight_dp(g, q.before_upper(), q.after_upper(), kDpPoints);
    seeds.push_back({kFamilyTriple, all, dp.t1, dp.t2, dp.t3});
  }
  const std::vector<std::int64_t> idx = thin_indices(n, kSeedPoints);
  const std::size_t m = idx.size();
  if (m < 2) return seeds;
  std::vector<double> d(m * m), gap(m * m, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      d[i * m + j] = g.upper_from_chord(chord_km(g.point(idx[i]), g.point(idx[j])));
    }
  }
  // gap[i][k] = min over thinned s <= i, e >= k of d(s, e): an upper bound on the true gap
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t k = m; k-- > i;) {
      double v = d[i * m + k];
      if (i > 0) v = std::min(v, gap[(i - 1) * m + k]);
      if (k + 1 < m) v = std::min(v, gap[i * m + k + 1]);
      gap[i * m + k] = v;
    }
  }
  const std::size_t nt = rules.types.size();
  std::vector<double> best(nt, 0);
  std::vector<std::array<std::int64_t, 3>> arg(nt, {-1, -1, -1});
  // A closed candidate's rank, -1 when it does not close: whether it closes and what is deducted
  // are the scorer's closing rule; the final rounding is left out, since it would only make
  // ties among thinned candidates whose estimates differ.
  const auto closes = [&](const FlightType& ty, double dist, double g_km) {
    const Closing c = close_flight(rules, ty, dist, g_km);
    return c.closed ? (dist - c.penalty_km) * ty.multiplier : -1.0;
  };
  // A closed rank is at most dist * multiplier (the deduction is never negative and the
  // multiplier positive), so a candidate whose dist * multiplier does not beat the best rank
  // so far cannot replace it: the closing rule, the dearest part, is skipped for it and the
  // seeds are the same.
  const auto can_beat = [&](std::size_t t, double dist) {
    return !(rules.types[t].multiplier > 0) || dist * rules.types[t].multiplier > best[t];
  };
  // The types each loop looks at, so the innermost loop (m^3 / 6 triples) visits only the
  // triangle types; the order of the types within a loop is the rule set's, as before.
  std::vector<std::size_t> oar2, triangles;
  bool shares = false;  // some triangle type has a leg-share rule
  for (std::size_t t = 0; t < nt; ++t) {
    const FlightType& ty = rules.types[t];
    if (ty.kind == FlightKind::kOutAndReturn2) oar2.push_back(t);
    if (ty.kind == FlightKind::kTriangle) {
      triangles.push_back(t);
      shares = shares || ty.min_leg_fraction > 0 || ty.max_leg_fraction > 0;
    }
  }
  // A triangle's perimeter from thinned i, j, k is d[i][j] + d[j][k] + d[k][i] <= (the largest
  // d[i][j] over j in [i, k]) + into[i][k] + d[k][i], into[i][k] = the largest d[j][k] over j in
  // [i, k] (floating-point sums are monotone, so the bound holds as computed). When no triangle
  // type can beat its best rank at that bound, no j can: the j loop is skipped, the seeds are
  // the same.
  std::vector<double> into(m * m, 0);
  for (std::size_t k = 0; k < m; ++k) {
    double v = 0;
    for (std::size_t i = k + 1; i-- > 0;) into[i * m + k] = v = std::max(v, d[i * m + k]);
  }
  const auto some_triangle_can_beat = [&](double perimeter_bound) {
    return std::any_of(triangles.begin(), triangles.end(), [&](std::size_t t) {
      return can_beat(t, perimeter_bound - 6 * rules.types[t].cylinder_radius_km);
    });
  };
  // A triangle's rank from legs a = d[i][j], b = d[j][k], c = d[k][i] (-1: not valid).
  const auto triangle_rank = [&](const FlightType& ty, double a, double b, double c, double gk) {
    const double p = a + b + c;
    const double dist = p - 6 * ty.cylinder_radius_km;
    if (p <= 0 || dist < ty.min_distance_km) return -1.0;
    if (ty.min_leg_fraction > 0 && std::min({a, b, c}) < ty.min_leg_fraction * p) return -1.0;
    if (ty.max_leg_fraction > 0 && std::max({a, b, c}) > ty.max_leg_fraction * p) return -1.0;
    return closes(ty, dist, gk);
  };
  // A first pass over every 4th thinned fix: its best rank R is some candidate's of the full
  // pass, so the full pass's best V >= R. The full pass keeps the first candidate (in its
  // order) strictly above its running best, i.e. the first to reach V, from any start below V;
  // starting just below R it is the same candidate, and can_beat skips far more.
  constexpr std::size_t kFirstPassStep = 4;
  for (std::size_t i = 0; i < m; i += kFirstPassStep) {
    for (std::size_t k = i; k < m; k += kFirstPassStep) {
      for (std::size_t j = i; j <= k; j += kFirstPassStep) {
        for (std::size_t t : triangles) {
          const double s = triangle_rank(rules.types[t], d[i * m + j], d[j * m + k], d[k * m + i],
                                         gap[i * m + k]);
          if (s > 0 && std::nextafter(s, 0.0) > best[t]) best[t] = std::nextafter(s, 0.0);
        }
      }
    }
  }
  // A perimeter at or below which no triangle type can beat its best rank (can_beat is
  // monotone in the perimeter, and each type's threshold is checked, not assumed): one
  // comparison rejects most triples; -inf when some type's threshold cannot be put so.
  const auto perimeter_none_beats = [&]() {
    double p = std::numeric_limits<double>::infinity();
    for (std::size_t t : triangles) {
      const FlightType& ty = rules.types[t];
      const double r6 = 6 * ty.cylinder_radius_km;
      const double at = ty.multiplier > 0 ? (best[t] / ty.multiplier + r6) * (1 - 1e-12) : 0;
      p = std::min(p, ty.multiplier > 0 && !can_beat(t, at - r6)
                          ? at
                          : -std::numeric_limits<double>::infinity());
    }
    return p;
  };
  for (std::size_t i = 0; i < m; ++i) {
    const double* from_i = &d[i * m];
    double out_of_i = 0;  // the largest d[i][j] over j in [i, k]
    for (std::size_t k = i; k < m; ++k) {
      out_of_i = std::max(out_of_i, from_i[k]);
      const double gk = gap[i * m + k];
      for (std::size_t t : oar2) {
        const FlightType& ty = rules.types[t];
        const double dist = 2 * from_i[k];
        if (!can_beat(t, dist)) continue;
        const double s = dist >= ty.min_distance_km ? closes(ty, dist, gk) : -1;
        if (s > best[t]) best[t] = s, arg[t] = {idx[i], idx[k], 0};
      }
      if (triangles.empty()) continue;
      const double c = d[k * m + i];
      if (!some_triangle_can_beat(out_of_i + into[i * m + k] + c)) continue;
      double none_beat = perimeter_none_beats();
      for (std::size_t j = i; j <= k; ++j) {
        const double a = from_i[j], b = d[j * m + k];
        const double p = a + b + c;
        if (p <= none_beat || p <= 0) continue;
        const double shortest = shares ? std::min({a, b, c}) : 0;
        const double longest = shares ? std::max({a, b, c}) : 0;
        for (std::size_t t : triangles) {
          const FlightType& ty = rules.types[t];
          const double dist = p - 6 * ty.cylinder_radius_km;
          if (dist < ty.min_distance_km || !can_beat(t, dist)) continue;
          if (ty.min_leg_fraction > 0 && shortest < ty.min_leg_fraction * p) continue;
          if (ty.max_leg_fraction > 0 && longest > ty.max_leg_fraction * p) continue;
          const double s = closes(ty, dist, gk);
          if (s > best[t]) best[t] = s, arg[t] = {idx[i], idx[j], idx[k]}, none_beat = -1;
        }
        if (none_beat < 0) none_beat = perimeter_none_beats();
      }
    }
  }
  for (std::size_t t = 0; t < nt; ++t) {
    if (arg[t][0] < 0) continue;
    const std::uint16_t bit = static_cast<std::uint16_t>(1u << t);
    seeds.push_back({static_cast<std::uint8_t>(family_of(rules.types[t].kind)), bit, arg[t][0],
                     arg[t][1], arg[t][2]});
  }
  return seeds;
}

}  // namespace optiline::xc
