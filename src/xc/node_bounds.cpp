// Node bounds of the XC branch and bound (node_bounds.hpp).
//
// Admissibility. Every bound is an upper bound on the score of every candidate inside the node:
//  - leg lengths are bounded by the largest chord between the two boxes (exact per axis), turned
//    into a surface distance that is never shorter (TrackGeometry::upper_from_chord);
//  - each bounded leg goes through the same round_to() as the score: rounding is monotone, so
//    round(upper) >= round(exact); sums and the final rounding stay monotone;
//  - minimum distances (closing gap, leg-share tests) use the smallest chord between boxes,
//    which is a true lower bound even for overlapping boxes;
//  - the closing gap of a node is the exact closest pair of the relaxed prefix/suffix sets;
//  - the closing rule itself is candidate.hpp's close_flight, the scorer's own.
#include "xc/node_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "xc/chord_lanes.hpp"

namespace optiline::xc {

bool NodeBounds::force_sse2_ = false;

namespace {

// Slack of the leg-share tests, which compare products and quotients of bounds that the exact
// scorer compares as plain doubles: a relative 1e-12 (thousands of ulps) plus 1e-12 km, so
// floating-point error never prunes a candidate the scorer would accept.
constexpr double kShareRelSlack = 1e-12;
constexpr double kShareAbsSlackKm = 1e-12;

// FAI out-and-return (out_and_return_1) bounds, over a closing gap g <= the fixed limit, which
// rules.cpp caps at 10 km. The turn is scored to M, the lat/lon average of start s and finish
// e; the bound measures to the box of the 3-D averages C = (s + e) / 2. Expanding the unit
// vector at M in the (equal and opposite) latitude and longitude offsets of s and e, the first
// order cancels and, with b the bearing from s to e and R the earth's radius,
//   M - C = g^2 / 8R up (the chord's sagitta)
//         + g^2 tan(lat) / 4R (sin^2(b) / 2 north - sin(b) cos(b) east),
// of length at most g^2 / 8R sqrt(1 + 4/3 tan^2(lat)) (the horizontal part peaks at
// sin^2 b = 2/3): at 10 km 1.97 m at the equator, 6.5 m at 70 degrees, 65 m at 88 degrees
// (the 1 m allowed here before was short beyond 3 km at 60 degrees; tests/xc/node_bounds_test).
// Against GeographicLib geodesics (gaps of 0.81 and 10.01 km, every 5 degrees of bearing, up to
// 89.8 degrees) the formula, taken at the track's largest |latitude|, is within 0.6% of the
// largest offset on either earth model (WGS84's radius of curvature, 6335 km at the equator,
// is below the sphere's 6371 km).
// - kMidOffsetSafety: room over that 0.6%.
// - kMinMidPadKm: never below the 1 m used before, which the built-in sets' 800 m limit needs
//   nowhere below 89 degrees (their offset is at most 5 cm at 60 degrees), so their searches run
//   node for node as before.
// - kHalfGapShare: d(turn, M) <= d(turn, s) + d(s, M); M lies along the gap up to
//   g^2 tan(lat) / 4R sin^2(b) cos(b) <= 0.0962 g^2 tan(lat) / R from its middle, so
//   d(s, M) <= g/2 (1 + 0.19 g tan(lat) / R): 0.5043 g at 89 degrees and 10 km (GeographicLib:
//   0.5045), so 0.505 holds up to kMaxMeasuredLatDeg.
// - kMaxMeasuredLatDeg: beyond it (within 111 km of a pole), or when the track spans more than
//   180 degrees of longitude (it may cross the antimeridian, where the lat/lon average lies on
//   the far side of the earth), neither bound holds: the node is bounded by the longest
//   distance on either earth model (kLongestDistanceKm: half a meridian is 20004 km on WGS84,
//   half the equator 20038 km; 20100 is above both and the sphere's 20015 km).
// - kGapLimitPadKm: the gap of a valid candidate is at most the limit; 10 m of room keeps the
//   limit's own rounding (leg decimals) and chord-to-arc error out of the way.
// - kViaEndsPadKm: absolute room for the sum's floating-point error.
constexpr double kMidOffsetSafety = 1.25;
constexpr double kMinMidPadKm = 1e-3;
constexpr double kHalfGapShare = 0.505;
constexpr double kMaxMeasuredLatDeg = 89.0;
constexpr double kLongestDistanceKm = 20100.0;
constexpr double kGapLimitPadKm = 0.01;
constexpr double kViaEndsPadKm = 1e-6;

}  // namespace

/** The chord bounds between a node's boxes: uAB the largest surface distance, lAB the smallest,
 *  each computed the first time a type's bound asks for it (several types share them). */
struct NodeBounds::Chords {
  const TrackGeometry& g;
  const Box3 &b0, &b1, &b2;
  double u01 = -1, u12 = -1, u20 = -1, l01 = -1, l12 = -1, l20 = -1;
  double up(const Box3& a, const Box3& b) const noexcept {
    return g.upper_from_chord(max_chord_km(a, b));
  }
  double lo(const Box3& a, const Box3& b) const noexcept {
    return g.lower_from_chord(min_chord_km(a, b));
  }
  void uppers01_12() noexcept {
    if (u01 < 0) u01 = up(b0, b1), u12 = up(b1, b2);
  }
  void upper20() noexcept {
    if (u20 < 0) u20 = up(b2, b0);
  }
  void lowers() noexcept {
    if (l01 < 0) l01 = lo(b0, b1), l12 = lo(b1, b2), l20 = lo(b2, b0);
  }
  double path_mid = -1, path_all = -1, gap = -1;  // shared-vertex, corner path, closing gap
  // The triangle bound's distance sums at cut r2 (twice the cylinder radius), kept for the
  // next triangle type with the same cut: d = round_final of the three rounded largest legs,
  // dmin of the three rounded smallest (-1: not yet); a0..a2 and m0..m2 the rounded legs.
  double tri_cut = -1, tri_d = -1, tri_a[3] = {0, 0, 0};
  double min_cut = -1, tri_dmin = -1, tri_m[3] = {0, 0, 0};
};

NodeBounds::NodeBounds(TreeQueries& q, const RuleSet& rules)
    : q_(q),
      g_(q.geometry()),
      tree_(q.tree()),
      rules_(rules),
      // round_to rounds to the nearest unit, so it adds at most half a unit; the factor and the
      // 1e-12 km cover its own floating-point error (scaling by 10^decimals and back).
      half_unit_(0.5 * std::pow(10.0, -rules.leg_decimals) * (1 + 1e-9) + 1e-12) {
#if OPTILINE_XC_AVX2
  avx2_ = !force_sse2_ && __builtin_cpu_supports("avx2");
#endif
  double max_abs_lat = 0, lon_min = 180, lon_max = -180;
  for (std::int64_t i = 0; i < g_.size(); ++i) {
    const geo::LatLon p = g_.latlon(i);
    max_abs_lat = std::max(max_abs_lat, std::abs(p.lat_deg));
    lon_min = std::min(lon_min, p.lon_deg);
    lon_max = std::max(lon_max, p.lon_deg);
  }
  if (max_abs_lat <= kMaxMeasuredLatDeg && lon_max - lon_min <= 180) {
    const double tan_lat = std::tan(max_abs_lat * std::numbers::pi / 180);
    mid_offset_per_gap2_ = kMidOffsetSafety / (8 * geo::kFaiEarthRadiusKm) *
                           std::sqrt(1 + 4.0 / 3.0 * tan_lat * tan_lat);
  }
}

/** The closing gap of node n, closed by ranges r[0] and r[`last`]: a child's pairs are a subset
 *  of its parent's (a split only narrows a range), so the parent's closest pair, when it is
 *  still a pair of the child, answers the child's query (TreeQueries::closing_lower_within). */
double NodeBounds::gap(const BBNode& n, const BBNode* parent, int last) const noexcept {
  const std::int64_t b = tree_.last(n.r[0]), a = tree_.first(n.r[last]);
  if (parent == nullptr) return q_.closing_lower(b, a);
  return q_.closing_lower_within(b, a, tree_.last(parent->r[0]), tree_.first(parent->r[last]));
}

double NodeBounds::bound(BBNode& n, const std::vector<double>& floors,
                         const BBNode* parent) noexcept {
  const std::uint16_t in = n.alive;
  std::uint16_t out = 0;
  double key = 0;
  Chords c{g_, tree_.box(n.r[0]), tree_.box(n.r[1]), tree_.box(n.r[2])};
  for (std::size_t t = 0; t < rules_.types.size(); ++t) {
    if (!((in >> t) & 1u)) continue;
    const FlightType& ty = rules_.types[t];
    double b = 0;
    switch (ty.kind) {
      case FlightKind::kOpenDistance:
        b = open_distance(ty, n, c, floors[t]);
        break;
      case FlightKind::kTriangle:
        b = triangle(ty, c);
        if (b > 0 && may_beat_closed(ty, b, floors[t])) {
          if (c.gap < 0) c.gap = gap(n, parent, 2);
          b = closed_bound(ty, b, c.gap);
        } else {
          b = 0;
        }
        break;
      case FlightKind::kOutAndReturn2:
        b = out_and_return2(ty, c);
        if (b > 0 && may_beat_closed(ty, b, floors[t])) {
          if (c.gap < 0) c.gap = gap(n, parent, 1);
          b = closed_bound(ty, b, c.gap);
        } else {
          b = 0;
        }
        break;
      case FlightKind::kOutAndReturn1:
        b = out_and_return1(ty, n);
        break;
    }
    if (b > floors[t]) {
      out |= static_cast<std::uint16_t>(1u << t);
      key = std::max(key, b);
    }
  }
  n.alive = out;
  n.key = key;
  return key;
}

/** Open distance: start, t1, t2, t3, finish; the start and finish are bounded by the furthest
 *  fixes before t1's range and after t3's (TreeQueries' per-node bounds). */
double NodeBounds::open_distance(const FlightType& ty, const BBNode& n, Chords& c,
                                 double floor) const noexcept {
  c.uppers01_12();
  const double r = ty.cylinder_radius_km;
  double middle = std::max(0.0, R(c.u01) - 2 * r) + std::max(0.0, R(c.u12) - 2 * r);
  if (r == 0) {
    // The two middle legs share t2: on a straight stretch the independent maxima overstate
    // them by twice the box, the shared-vertex bound does not. Each of its two legs gains at
    // most half a unit from rounding.
    if (c.path_mid < 0) c.path_mid = shared_vertex_bound(n);
    middle = std::min(middle, c.path_mid + 2 * half_unit_);
  }
  double sum = std::max(0.0, R(q_.node_before_upper(n.r[0])) - r) + middle +
               std::max(0.0, R(q_.node_after_upper(n.r[2])) - r);
  if (F(F(sum) * ty.multiplier) > floor) {
    // Not pruned by the per-leg bound: try the path bound, which keeps each turnpoint at one
    // point of its box for both of its legs (four legs, each up to half a unit from rounding).
    // With cylinders each leg is max(0, round(x) - cut) <= round(x) - cut + (cut if x may fall
    // below cut).
    if (c.path_all < 0) c.path_all = corner_path_bound(n);
    double path = c.path_all + 4 * half_unit_;
    if (r > 0) {
      c.lowers();
      const double first_lo = g_.lower_from_chord(min_chord_km(tree_.box(tree_.leaves()), c.b0));
      const double last_lo =
          g_.lower_from_chord(min_chord_km(c.b2, tree_.box(tree_.leaves() + g_.size() - 1)));
      const double lows[4] = {first_lo, c.l01, c.l12, last_lo};
      const double cuts[4] = {r, 2 * r, 2 * r, r};
      for (int i = 0; i < 4; ++i) path -= lows[i] >= cuts[i] ? cuts[i] : 0.0;
    }
    sum = std::min(sum, path);
  }
  const double d = F(sum);
  if (d < ty.min_distance_km) return 0;
  return F(d * ty.multiplier);
}

/** Triangle: a bound on the distance D (before closing), 0 when no candidate of the node can
 *  meet the type's minimum distance or leg shares. */
double NodeBounds::triangle(const FlightType& ty, Chords& c) const noexcept {
  // The sums depend on the node and the cut only, so the types of a rule set (which share
  // one cylinder radius) compute them once per node; the same doubles either way.
  const double r2 = 2 * ty.cylinder_radius_km;
  if (c.tri_cut != r2) {
    c.uppers01_12();
    c.upper20();
    c.tri_a[0] = std::max(0.0, R(c.u01) - r2);
    c.tri_a[1] = std::max(0.0, R(c.u12) - r2);
    c.tri_a[2] = std::max(0.0, R(c.u20) - r2);
    c.tri_d = F(c.tri_a[0] + c.tri_a[1] + c.tri_a[2]);
    c.tri_cut = r2;
  }
  const double a0 = c.tri_a[0], a1 = c.tri_a[1], a2 = c.tri_a[2];
  double d = c.tri_d;
  if (ty.min_leg_fraction > 0 || ty.max_leg_fraction > 0) {
    if (c.min_cut != r2) {
      c.lowers();
      c.tri_m[0] = std::max(0.0, R(c.l01) - r2);
      c.tri_m[1] = std::max(0.0, R(c.l12) - r2);
      c.tri_m[2] = std::max(0.0, R(c.l20) - r2);
      c.tri_dmin = F(c.tri_m[0] + c.tri_m[1] + c.tri_m[2]);
      c.min_cut = r2;
    }
    const double m0 = c.tri_m[0], m1 = c.tri_m[1], m2 = c.tri_m[2];
    const double dmin = c.tri_dmin;
    if (ty.min_leg_fraction > 0) {
      // A valid candidate's shortest leg (<= umin) is at least the share of its D (>= dmin) ...
      const double umin = std::min({a0, a1, a2});
      if (umin < ty.min_leg_fraction * dmin * (1 - kShareRelSlack)) return 0;
      // ... so its D is at most umin / share.
      d = std::min(d, umin / ty.min_leg_fraction * (1 + kShareRelSlack) + kShareAbsSlackKm);
    }
    // A valid candidate's longest leg (>= the largest smallest leg) is at most the share of D.
    if (ty.max_leg_fraction > 0 &&
        std::max({m0, m1, m2}) >
            ty.max_leg_fraction * d * (1 + kShareRelSlack) + kShareAbsSlackKm) {
      return 0;
    }
  }
  if (d <= 0 || d < ty.min_distance_km) return 0;
  return d;
}

/** Out-and-return around two turnpoints: a bound on the distance D (before closing). */
double NodeBounds::out_and_return2(const FlightType& ty, Chords& c) const noexcept {
  c.uppers01_12();
  const double d = F(2 * R(c.u01));
  if (d <= 0 || d < ty.min_distance_km) return 0;
  return d;
}

/** FAI out-and-return: r[0] start, r[1] turnpoint, r[2] finish. The closing limit is fixed
 *  (rules.cpp enforces it), so a valid start/finish pair is at most `limit` apart, and the turn
 *  at their midpoint is then within about limit/2 of the start and within mid_pad of the
 *  averaged box. */
double NodeBounds::out_and_return1(const FlightType& ty, const BBNode& n) const noexcept {
  const Box3& b0 = tree_.box(n.r[0]);
  const Box3& b1 = tree_.box(n.r[1]);
  const Box3& b2 = tree_.box(n.r[2]);
  const auto up = [&](const Box3& a, const Box3& b) {
    return g_.upper_from_chord(max_chord_km(a, b));
  };
  const double limit = closing_limit_km(rules_, ty, 0);
  const double gse = g_.lower_from_chord(min_chord_km(b0, b2));
  if (gse > limit) return 0;
  if (mid_offset_per_gap2_ < 0) return closed_bound(ty, F(2 * R(kLongestDistanceKm)), gse);
  const double gap = limit + kGapLimitPadKm;
  const double mid_pad = std::max(kMinMidPadKm, mid_offset_per_gap2_ * gap * gap);
  Box3 mid;
  for (int a = 0; a < 3; ++a) {
    mid.lo[a] = (b0.lo[a] + b2.lo[a]) / 2;
    mid.hi[a] = (b0.hi[a] + b2.hi[a]) / 2;
  }
  const double via_mid = g_.upper_from_chord(max_chord_km(b1, mid) + mid_pad);
  const double via_ends =
      std::min(up(b1, b0), up(b1, b2)) + std::min(up(b0, b2), gap) * kHalfGapShare + kViaEndsPadKm;
  const double d = F(2 * R(std::min(via_mid, via_ends)));
  if (d <= 0 || d < ty.min_distance_km) return 0;
  return closed_bound(ty, d, gse);
}

/** Whether a closed type's bound at distance bound `d` may beat `floor`: its score is
 *  round_final((D - penalty) x m) <= round_final(D x m) (the penalty is never negative, the
 *  multiplier positive, rounding and floating-point arithmetic monotone), so when the latter
 *  does not beat the floor, neither does closed_bound at any gap, and the closing gap, the
 *  dearest part of the bound (a closest-pair search), is not asked for. The bound's outcome
 *  (alive bit and key) is the same either way. */
bool NodeBounds::may_beat_closed(const FlightType& ty, double d, double floor) const noexcept {
  return !(ty.multiplier > 0) || F(d * ty.multiplier) > floor;
}

/** The bound of a closed type at distance bound `d` with closing gap at least `gap`: the
 *  closing rule at the smallest gap (a larger gap only deducts more). */
double NodeBounds::closed_bound(const FlightType& ty, double d, double gap) const noexcept {
  const Closing c = close_flight(rules_, ty, d, gap);
  return c.closed ? std::max(0.0, c.score) : 0.0;
}

/** max over t1 in a, t2 in m, t3 in b of d(t1, t2) + d(t2, t3), bounded above: for fixed
 *  ends, f(maxchord(a, p)) + f(maxchord(p, b)) is convex in p (f = chord-to-arc bound, convex
 *  and increasing), so its maximum over the box m is at one of m's 8 corners. */
double NodeBounds::shared_vertex_bound(const BBNode& n) const noexcept {
#if defined(__SSE2__)
  return shared_vertex_sse2(n);
#endif
  const Box3& a = tree_.box(n.r[0]);
  const Box3& m = tree_.box(n.r[1]);
  const Box3& b = tree_.box(n.r[2]);
  double best = 0;
  for (int c = 0; c < 8; ++c) {
    const double x = (c & 1) ? m.hi[0] : m.lo[0];
    const double y = (c & 2) ? m.hi[1] : m.lo[1];
    const double z = (c & 4) ? m.hi[2] : m.lo[2];
    const Box3 v{{x, y, z}, {x, y, z}};
    best = std::max(
        best, g_.upper_from_chord(max_chord_km(a, v)) + g_.upper_from_chord(max_chord_km(v, b)));
  }
  return best;
}

/** Upper bound on start..t1..t2..t3..finish over the node, through the corners of the boxes:
 *  the start lies in start_box(r0), the finish in end_box(r2), and the length is convex in
 *  each turnpoint's position (sum of convex chord-to-arc bounds of convex chord lengths), so
 *  its maximum over a product of boxes is at a combination of corners; a DP over the 8
 *  corners of each box finds it. */
double NodeBounds::corner_path_bound(const BBNode& n) const noexcept {
  const Box3& sb = q_.start_box(n.r[0]);
  const Box3& eb = q_.end_box(n.r[2]);
#if defined(__SSE2__)
  return corner_path_sse2(n);
#endif
  Vec3 c[3][8];
  for (int k = 0; k < 3; ++k) {
    const Box3& b = tree_.box(n.r[k]);
    for (int i = 0; i < 8; ++i) {
      c[k][i] = {(i & 1) ? b.hi[0] : b.lo[0], (i & 2) ? b.hi[1] : b.lo[1],
                 (i & 4) ? b.hi[2] : b.lo[2]};
    }
  }
  const auto to_box = [](const Vec3& v) { return Box3{{v.x, v.y, v.z}, {v.x, v.y, v.z}}; };
  double first[8], last[8];
  for (int i = 0; i < 8; ++i) {
    first[i] = g_.upper_from_chord(max_chord_km(sb, to_box(c[0][i])));
    last[i] = g_.upper_from_chord(max_chord_km(to_box(c[2][i]), eb));
  }
  double best = 0;
  for (int j = 0; j < 8; ++j) {
    double left = 0, right = 0;
    for (int i = 0; i < 8; ++i) {
      left = std::max(left, first[i] + g_.upper_from_chord(chord_km(c[0][i], c[1][j])));
      right = std::max(right, g_.upper_from_chord(chord_km(c[1][j], c[2][i])) + last[i]);
    }
    best = std::max(best, left + right);
  }
  return best;
}

#if defined(__SSE2__)
// SSE2 forms of the corner bounds, two corners at a time: on a long straight glide they are most
// of the search (record_de_france: 85% of its instructions). Each lane does the scalar code's
// operations in its order (max_chord_km's and chord_km's sums of squares and root,
// upper_from_chord's series; SSE2 arithmetic is the scalar IEEE arithmetic), and maxima are
// exact whatever their order, so every bound is the same double as the scalar code's, which
// the other targets compile. A chord past the series' range (a quarter of the radius) goes
// through the scalar upper_from_chord.
namespace {

/** The eight corners of a box, coordinate by coordinate (corner i: bit 0 x, bit 1 y, bit 2 z
 *  at hi, else lo, as corner_path_bound numbers them). */
struct Corners {
  alignas(16) double x[8], y[8], z[8];
  explicit Corners(const Box3& b) noexcept {
    for (int i = 0; i < 8; ++i) {
      x[i] = (i & 1) ? b.hi[0] : b.lo[0];
      y[i] = (i & 2) ? b.hi[1] : b.lo[1];
      z[i] = (i & 4) ? b.hi[2] : b.lo[2];
    }
  }
};

/** max_chord_km(box, corner) of corners i and i + 1. */
inline __m128d box_to_corners(const Box3& b, const Corners& c, int i) noexcept {
  __m128d s = _mm_setzero_pd();
  const double* axis[3] = {c.x, c.y, c.z};
  for (int k = 0; k < 3; ++k) {
    const __m128d p = _mm_load_pd(axis[k] + i);
    const __m128d d =
        _mm_max_pd(_mm_sub_pd(_mm_set1_pd(b.hi[k]), p), _mm_sub_pd(p, _mm_set1_pd(b.lo[k])));
    s = _mm_add_pd(s, _mm_mul_pd(d, d));
  }
  return _mm_sqrt_pd(s);
}

/** chord_km(corner, point) of corners i and i + 1. */
inline __m128d corners_to_point(const Corners& c, int i, double x, double y, double z) noexcept {
  const __m128d dx = _mm_sub_pd(_mm_load_pd(c.x + i), _mm_set1_pd(x));
  const __m128d dy = _mm_sub_pd(_mm_load_pd(c.y + i), _mm_set1_pd(y));
  const __m128d dz = _mm_sub_pd(_mm_load_pd(c.z + i), _mm_set1_pd(z));
  return _mm_sqrt_pd(
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
}

inline double lane_max(__m128d v) noexcept {
  alignas(16) double h[2];
  _mm_store_pd(h, v);
  return std::max(h[0], h[1]);
}

#if OPTILINE_XC_AVX2
// The same lanes four at a time where the processor has AVX2 (chosen at run time: the build
// targets plain x86-64). AVX2 without FMA is the same IEEE arithmetic, each lane the same
// operations in the same order as Upper2, box_to_corners and corners_to_point, so every bound
// is the same double (tests/xc/node_bounds_test.cpp compares the two).
/** box_to_corners of corners i .. i + 3. */
OPTILINE_AVX2_FN inline __m256d box_to_corners4(const Box3& b, const Corners& c, int i) noexcept {
  __m256d s = _mm256_setzero_pd();
  const double* axis[3] = {c.x, c.y, c.z};
  for (int k = 0; k < 3; ++k) {
    const __m256d p = _mm256_loadu_pd(axis[k] + i);
    const __m256d d = _mm256_max_pd(_mm256_sub_pd(_mm256_set1_pd(b.hi[k]), p),
                                    _mm256_sub_pd(p, _mm256_set1_pd(b.lo[k])));
    s = _mm256_add_pd(s, _mm256_mul_pd(d, d));
  }
  return _mm256_sqrt_pd(s);
}

/** corners_to_point of corners i .. i + 3. */
OPTILINE_AVX2_FN inline __m256d corners_to_point4(const Corners& c, int i, double x, double y,
                                                  double z) noexcept {
  const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(c.x + i), _mm256_set1_pd(x));
  const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(c.y + i), _mm256_set1_pd(y));
  const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(c.z + i), _mm256_set1_pd(z));
  return _mm256_sqrt_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                      _mm256_mul_pd(dz, dz)));
}

OPTILINE_AVX2_FN inline double lane_max4(__m256d v) noexcept {
  alignas(32) double h[4];
  _mm256_store_pd(h, v);
  return std::max(std::max(h[0], h[1]), std::max(h[2], h[3]));
}

/** shared_vertex_sse2's maximum, four corners at a time. */
OPTILINE_AVX2_FN double shared_vertex_avx2(const TrackGeometry& g, const Box3& a, const Corners& v,
                                           const Box3& b) noexcept {
  __m256d best = _mm256_setzero_pd();
  for (int i = 0; i < 8; i += 4) {
    best = _mm256_max_pd(best, _mm256_add_pd(upper4(g, box_to_corners4(a, v, i)),
                                             upper4(g, box_to_corners4(b, v, i))));
  }
  return lane_max4(best);
}

/** half_path_sse2's eight paths, four corners at a time. */
OPTILINE_AVX2_FN void half_path_avx2(const TrackGeometry& g, const Corners& ends,
                                     const Corners& mid, const Box3& eb, double path[8]) noexcept {
  alignas(32) double to_end[8];
  for (int i = 0; i < 8; i += 4)
    _mm256_store_pd(to_end + i, upper4(g, box_to_corners4(eb, ends, i)));
  for (int j = 0; j < 8; ++j) {
    __m256d m = _mm256_setzero_pd();
    for (int i = 0; i < 8; i += 4) {
      const __m256d leg = upper4(g, corners_to_point4(ends, i, mid.x[j], mid.y[j], mid.z[j]));
      m = _mm256_max_pd(m, _mm256_add_pd(_mm256_load_pd(to_end + i), leg));
    }
    path[j] = lane_max4(m);
  }
}
#endif

}  // namespace

double NodeBounds::shared_vertex_sse2(const BBNode& n) const noexcept {
  const Upper2 upper(g_);
  const Corners v(tree_.box(n.r[1]));
  const Box3& a = tree_.box(n.r[0]);
  const Box3& b = tree_.box(n.r[2]);
#if OPTILINE_XC_AVX2
  if (avx2_) return shared_vertex_avx2(g_, a, v, b);
#endif
  __m128d best = _mm_setzero_pd();
  for (int i = 0; i < 8; i += 2) {
    best = _mm_max_pd(best,
                      _mm_add_pd(upper(box_to_corners(a, v, i)), upper(box_to_corners(b, v, i))));
  }
  return lane_max(best);
}

const double* NodeBounds::half_path_sse2(HalfPaths& cache, std::int32_t ra, std::int32_t rb,
                                         bool left) const noexcept {
  const std::uint32_t slot =
      (static_cast<std::uint32_t>(ra) * 2654435761u ^ static_cast<std::uint32_t>(rb) * 40503u) &
      (kHalfPathSlots - 1);
  HalfPath& h = cache[slot];
  if (h.ra == ra && h.rb == rb) return h.path;
  // left: the end box is start_box(ra), the corners' box ra, the shared turnpoint's box rb;
  // right: the shared turnpoint's box ra, the corners' box rb, the end box end_box(rb).
  const Upper2 upper(g_);
  const Corners ends(tree_.box(left ? ra : rb)), mid(tree_.box(left ? rb : ra));
  const Box3& eb = left ? q_.start_box(ra) : q_.end_box(rb);
#if OPTILINE_XC_AVX2
  if (avx2_) {
    // (a + b == b + a in IEEE arithmetic: the left and right sums are the same double.)
    half_path_avx2(g_, ends, mid, eb, h.path);
    h.ra = ra;
    h.rb = rb;
    return h.path;
  }
#endif
  alignas(16) double to_end[8];
  for (int i = 0; i < 8; i += 2) _mm_store_pd(to_end + i, upper(box_to_corners(eb, ends, i)));
  for (int j = 0; j < 8; ++j) {
    __m128d m = _mm_setzero_pd();
    for (int i = 0; i < 8; i += 2) {
      const __m128d leg = upper(corners_to_point(ends, i, mid.x[j], mid.y[j], mid.z[j]));
      m = _mm_max_pd(m, left ? _mm_add_pd(_mm_load_pd(to_end + i), leg)
                             : _mm_add_pd(leg, _mm_load_pd(to_end + i)));
    }
    h.path[j] = lane_max(m);
  }
  h.ra = ra;
  h.rb = rb;
  return h.path;
}

double NodeBounds::corner_path_sse2(const BBNode& n) const noexcept {
  // Each corner j of the middle box: the best first two legs to it plus the best last two from
  // it. A child shares one of the two halves with its parent (the split moved one range), so
  // the halves are kept by their ranges and computed once.
  const double* left = half_path_sse2(left_paths_, n.r[0], n.r[1], true);
  const double* right = half_path_sse2(right_paths_, n.r[1], n.r[2], false);
  double best = 0;
  for (int j = 0; j < 8; ++j) best = std::max(best, left[j] + right[j]);
  return best;
}
#endif

}  // namespace optiline::xc
