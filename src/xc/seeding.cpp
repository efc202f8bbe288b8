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
// The first pass of the closed search looks at every 8th thinned fix (m^3 / 3072 triples): with
// the per-type scans of the full pass its best ranks save about as much at every 4th, 12th or
// 16th fix (callgrind: seeds 25.0 M instructions on flat-xcontest-100.59 at 8, 26.8 M at 4).
constexpr std::size_t kFirstPassStep = 8;

/** The thinned exhaustive search for the closed types (out-and-return around two turnpoints,
 *  triangles): per type, the first candidate in (i, k, j) order over the thinned fixes whose
 *  rank (D - deduction) x multiplier is strictly the greatest. */
class ClosedSearch {
 public:
  ClosedSearch(const TreeQueries& q, const RuleSet& rules)
      : rules_(rules),
        idx_(thin_indices(q.geometry().size(), kSeedPoints)),
        m_(idx_.size()),
        best_(rules.types.size(), 0),
        arg_(rules.types.size(), {-1, -1, -1}) {
    for (std::size_t t = 0; t < rules.types.size(); ++t) {
      const FlightType& ty = rules.types[t];
      if (ty.kind == FlightKind::kOutAndReturn2) oar2_.push_back(t);
      if (ty.kind == FlightKind::kTriangle) triangles_.push_back(t);
    }
    if (m_ >= 2) tables(q.geometry());
  }

  /** Runs both passes and appends one seed per closed type that found a candidate. */
  void append_seeds(std::vector<Seed>& seeds) {
    if (m_ < 2) return;
    first_pass();
    update_thresholds();
    full_pass();
    for (std::size_t t = 0; t < rules_.types.size(); ++t) {
      if (arg_[t][0] < 0) continue;
      const std::uint16_t bit = static_cast<std::uint16_t>(1u << t);
      seeds.push_back({static_cast<std::uint8_t>(family_of(rules_.types[t].kind)), bit, arg_[t][0],
                       arg_[t][1], arg_[t][2]});
    }
  }

 private:
  double d(std::size_t i, std::size_t j) const noexcept { return d_[i * m_ + j]; }

  /** d (chord bounds between thinned fixes), gap (gap[i][k] = min over thinned s <= i, e >= k
   *  of d(s, e): an upper bound on the true gap) and into (the largest d[j][k] over j in
   *  [i, k]). */
  void tables(const TrackGeometry& g) {
    const std::size_t m = m_;
    d_.resize(m * m);
    gap_.assign(m * m, std::numeric_limits<double>::infinity());
    into_.assign(m * m, 0);
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        d_[i * m + j] = g.upper_from_chord(chord_km(g.point(idx_[i]), g.point(idx_[j])));
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = m; k-- > i;) {
        double v = d(i, k);
        if (i > 0) v = std::min(v, gap_[(i - 1) * m + k]);
        if (k + 1 < m) v = std::min(v, gap_[i * m + k + 1]);
        gap_[i * m + k] = v;
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      double v = 0;
      for (std::size_t i = k + 1; i-- > 0;) into_[i * m + k] = v = std::max(v, d(i, k));
    }
  }

  /** A closed candidate's rank, -1 when it does not close: whether it closes and what is
   *  deducted are the scorer's closing rule; the final rounding is left out, since it would
   *  only make ties among thinned candidates whose estimates differ. */
  double closes(const FlightType& ty, double dist, double g_km) const noexcept {
    const Closing c = close_flight(rules_, ty, dist, g_km);
    return c.closed ? (dist - c.penalty_km) * ty.multiplier : -1.0;
  }

  /** A closed rank is at most dist * multiplier (the deduction is never negative and the
   *  multiplier positive), so a candidate whose dist * multiplier does not beat the best rank
   *  so far cannot replace it: the closing rule, the dearest part, is skipped for it and the
   *  seeds are the same. */
  bool can_beat(std::size_t t, double dist) const noexcept {
    return !(rules_.types[t].multiplier > 0) || dist * rules_.types[t].multiplier > best_[t];
  }

  /** A triangle's rank from legs a = d[i][j], b = d[j][k], c = d[k][i] (-1: not valid). */
  double triangle_rank(const FlightType& ty, double a, double b, double c,
                       double gk) const noexcept {
    const double p = a + b + c;
    const double dist = p - 6 * ty.cylinder_radius_km;
    if (p <= 0 || dist < ty.min_distance_km) return -1.0;
    if (ty.min_leg_fraction > 0 && std::min({a, b, c}) < ty.min_leg_fraction * p) return -1.0;
    if (ty.max_leg_fraction > 0 && std::max({a, b, c}) > ty.max_leg_fraction * p) return -1.0;
    return closes(ty, dist, gk);
  }

  /** Over every 8th thinned fix, the best triangle rank R of each type: some candidate of the
   *  full pass has it, so the full pass's best V >= R. The full pass keeps the first candidate
   *  (in its order) strictly above its running best, i.e. the first to reach V, from any start
   *  below V; starting just below R it is the same candidate, and can_beat skips far more. */
  void first_pass() {
    for (std::size_t i = 0; i < m_; i += kFirstPassStep) {
      for (std::size_t k = i; k < m_; k += kFirstPassStep) {
        for (std::size_t j = i; j <= k; j += kFirstPassStep) {
          for (std::size_t t : triangles_) {
            const double s =
                triangle_rank(rules_.types[t], d(i, j), d(j, k), d(k, i), gap_[i * m_ + k]);
            if (s > 0 && std::nextafter(s, 0.0) > best_[t]) best_[t] = std::nextafter(s, 0.0);
          }
        }
      }
    }
  }

  /** Every (i, k) pair: the out-and-return types, then the triangles through each j. */
  void full_pass() {
    for (std::size_t i = 0; i < m_; ++i) {
      double out_of_i = 0;  // the largest d[i][j] over j in [i, k]
      for (std::size_t k = i; k < m_; ++k) {
        out_of_i = std::max(out_of_i, d(i, k));
        for (std::size_t t : oar2_) out_and_return(t, i, k);
        if (triangles_.empty()) continue;
        // A perimeter through any j is at most out_of_i + into[i][k] + d[k][i] (the same sum
        // in the same order: floating-point addition is monotone in each operand).
        const std::uint32_t live = live_types(i, k, out_of_i + into_[i * m_ + k] + d(k, i));
        if (live) triangles_through(i, k, live);
      }
    }
  }

  void out_and_return(std::size_t t, std::size_t i, std::size_t k) {
    const FlightType& ty = rules_.types[t];
    const double dist = 2 * d(i, k);
    if (!can_beat(t, dist)) return;
    const double s = dist >= ty.min_distance_km ? closes(ty, dist, gap_[i * m_ + k]) : -1;
    if (s > best_[t]) best_[t] = s, arg_[t] = {idx_[i], idx_[k], 0};
  }

  /** Bit x: triangle type triangles_[x] may accept some triple (i, j, k), whose perimeter is
   *  at most `p_max`. Each test rejects only triples the full test (triangles_through) would
   *  reject, so the seeds are the same: a distance at most p_max - 6r is below the minimum
   *  or cannot beat the best rank (both monotone in the distance); the closing limit is
   *  non-decreasing in the distance (closing_limit_km: a maximum, a product by a non-negative
   *  share, a monotone rounding), so a gap above the limit at the largest distance closes at
   *  none; and the closing leg d[k][i] is one of the three legs, so with a share rule the
   *  shortest is at most d[k][i], which must reach the share of a perimeter above the type's
   *  threshold (perimeter_threshold). */
  std::uint32_t live_types(std::size_t i, std::size_t k, double p_max) const noexcept {
    std::uint32_t live = 0;
    const double c = d(k, i), gk = gap_[i * m_ + k];
    for (std::size_t x = 0; x < triangles_.size(); ++x) {
      const std::size_t t = triangles_[x];
      const FlightType& ty = rules_.types[t];
      const double dist_max = p_max - 6 * ty.cylinder_radius_km;
      if (dist_max < ty.min_distance_km || !can_beat(t, dist_max)) continue;
      if (gk > closing_limit_km(rules_, ty, dist_max)) continue;
      if (ty.min_leg_fraction > 0 && c < ty.min_leg_fraction * threshold_[x]) continue;
      live |= 1u << x;
    }
    return live;
  }

  /** A perimeter at or below which triangle type triangles_[x] cannot beat its best rank
   *  (checked with can_beat itself, not assumed); -inf where it cannot be put so. */
  double perimeter_threshold(std::size_t x) const noexcept {
    const std::size_t t = triangles_[x];
    const FlightType& ty = rules_.types[t];
    const double r6 = 6 * ty.cylinder_radius_km;
    const double at = ty.multiplier > 0 ? (best_[t] / ty.multiplier + r6) * (1 - 1e-12) : 0;
    return ty.multiplier > 0 && !can_beat(t, at - r6) ? at
                                                      : -std::numeric_limits<double>::infinity();
  }

  void update_thresholds() noexcept {
    threshold_.resize(triangles_.size());
    for (std::size_t x = 0; x < triangles_.size(); ++x) threshold_[x] = perimeter_threshold(x);
  }

  /** The triples (i, j, k) in j order, type by type for the live types (live_types): each
   *  type keeps its own best, so the types need not share a loop, and one comparison with the
   *  type's perimeter threshold rejects most triples. */
  void triangles_through(std::size_t i, std::size_t k, std::uint32_t live) {
    const double c = d(k, i), gk = gap_[i * m_ + k];
    const double* from_i = &d_[i * m_];
    const double* from_k = &d_[k * m_];  // d is symmetric: d[j][k] = d[k][j]
    for (std::size_t x = 0; x < triangles_.size(); ++x) {
      if (!((live >> x) & 1u)) continue;
      const std::size_t t = triangles_[x];
      const FlightType& ty = rules_.types[t];
      const double r6 = 6 * ty.cylinder_radius_km;
      const double min_share = ty.min_leg_fraction, max_share = ty.max_leg_fraction;
      double threshold = std::max(0.0, threshold_[x]);  // and p <= 0 is never a triangle
      for (std::size_t j = i; j <= k; ++j) {
        const double a = from_i[j], b = from_k[j];
        const double p = a + b + c;
        if (!(p > threshold)) continue;
        const double dist = p - r6;
        if (dist < ty.min_distance_km || !can_beat(t, dist)) continue;
        if (min_share > 0 && std::min({a, b, c}) < min_share * p) continue;
        if (max_share > 0 && std::max({a, b, c}) > max_share * p) continue;
        const double s = closes(ty, dist, gk);
        if (s > best_[t]) {
          best_[t] = s, arg_[t] = {idx_[i], idx_[j], idx_[k]};
          threshold_[x] = perimeter_threshold(x);
          threshold = std::max(0.0, threshold_[x]);
        }
      }
    }
  }

  const RuleSet& rules_;
  const std::vector<std::int64_t> idx_;
  const std::size_t m_;
  std::vector<double> d_, gap_, into_;
  // The types each loop looks at, so the innermost loop visits only the triangle types; the
  // order of the types within a loop is the rule set's.
  std::vector<std::size_t> oar2_, triangles_;
  std::vector<double> threshold_;  // per triangles_ entry: perimeter_threshold
  std::vector<double> best_;
  std::vector<std::array<std::int64_t, 3>> arg_;
};

}  // namespace

std::vector<Seed> seed_candidates(const TreeQueries& q, const RuleSet& rules) {
  std::vector<Seed> seeds;
  const std::uint16_t all = static_cast<std::uint16_t>((1u << rules.types.size()) - 1);
  const bool has_open =
      std::any_of(rules.types.begin(), rules.types.end(),
                  [](const FlightType& t) { return t.kind == FlightKind::kOpenDistance; });
  if (has_open) {
    const DpTuple dp = free_flight_dp(q.geometry(), q.before_upper(), q.after_upper(), kDpPoints);
    seeds.push_back({kFamilyTriple, all, dp.t1, dp.t2, dp.t3});
  }
  ClosedSearch(q, rules).append_seeds(seeds);
  return seeds;
}

}  // namespace optiline::xc
