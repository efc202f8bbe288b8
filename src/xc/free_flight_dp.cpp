// Thinned free-flight dynamic program: the solver's first lower bound (see the header).
#include "xc/free_flight_dp.hpp"

#include <algorithm>

#include "xc/chord_lanes.hpp"
#include "xc/rules.hpp"

namespace optiline::xc {
namespace {

/** Points in coordinate arrays, for the lanes. */
struct PointLanes {
  std::vector<double> x, y, z;
};

#if OPTILINE_XC_AVX2
OPTILINE_AVX2_FN void chords_from_avx2(const TrackGeometry& g, const PointLanes& p,
                                       std::size_t count, const Vec3& q, double* out) noexcept {
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(p.x.data() + i), _mm256_set1_pd(q.x));
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(p.y.data() + i), _mm256_set1_pd(q.y));
    const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(p.z.data() + i), _mm256_set1_pd(q.z));
    const __m256d c = _mm256_sqrt_pd(_mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz)));
    _mm256_storeu_pd(out + i, upper4(g, c));
  }
  for (; i < count; ++i) out[i] = g.upper_from_chord(chord_km({p.x[i], p.y[i], p.z[i]}, q));
}
#endif

/** out[i] = upper_from_chord(chord_km(p_i, q)) for i < count: four or two lanes at a time
 *  where the processor has them, each lane the scalar arithmetic in its order (chord_km's sum
 *  of squares, chord_lanes.hpp), so the same doubles as the scalar loop. */
void chords_from(const TrackGeometry& g, const PointLanes& p, std::size_t count, const Vec3& q,
                 double* out) noexcept {
  std::size_t i = 0;
#if OPTILINE_XC_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return chords_from_avx2(g, p, count, q, out);
#endif
#if defined(__SSE2__)
  const Upper2 upper(g);
  for (; i + 2 <= count; i += 2) {
    const __m128d dx = _mm_sub_pd(_mm_loadu_pd(p.x.data() + i), _mm_set1_pd(q.x));
    const __m128d dy = _mm_sub_pd(_mm_loadu_pd(p.y.data() + i), _mm_set1_pd(q.y));
    const __m128d dz = _mm_sub_pd(_mm_loadu_pd(p.z.data() + i), _mm_set1_pd(q.z));
    const __m128d c = _mm_sqrt_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
    _mm_storeu_pd(out + i, upper(c));
  }
#endif
  for (; i < count; ++i) out[i] = g.upper_from_chord(chord_km({p.x[i], p.y[i], p.z[i]}, q));
}

}  // namespace

std::vector<std::int64_t> thin_indices(std::int64_t n, std::int64_t max_points) {
  std::vector<std::int64_t> idx;
  if (n <= 0) return idx;
  const std::int64_t m = std::max<std::int64_t>(2, std::min(n, max_points));
  for (std::int64_t k = 0; k < m; ++k) {
    const std::int64_t i = m == 1 ? 0 : k * (n - 1) / (m - 1);
    if (idx.empty() || idx.back() != i) idx.push_back(i);
  }
  return idx;
}

DpTuple free_flight_dp(const TrackGeometry& g, const std::vector<double>& before_km,
                       const std::vector<double>& after_km, std::int64_t max_points) {
  const std::vector<std::int64_t> idx = thin_indices(g.size(), max_points);
  const std::size_t m = idx.size();
  // f[k][j]: best start..t_k ending with turnpoint k at idx[j]; arg[k][j]: previous turnpoint.
  std::vector<double> f1(m), f2(m), f3(m), row(m);
  std::vector<std::size_t> a2(m), a3(m);
  PointLanes lanes;
  for (std::size_t j = 0; j < m; ++j) {
    f1[j] = before_km[idx[j]];
    lanes.x.push_back(g.point(idx[j]).x);
    lanes.y.push_back(g.point(idx[j]).y);
    lanes.z.push_back(g.point(idx[j]).z);
  }
  for (std::size_t j = 0; j < m; ++j) {
    double b2 = -1, b3 = -1;
    std::size_t i2 = j, i3 = j;
    // the distances upper_from_chord(chord_km(p_i, p_j)) of this column, in lanes
    chords_from(g, lanes, j + 1, g.point(idx[j]), row.data());
    for (std::size_t i = 0; i <= j; ++i) {
      const double d = row[i];
      if (f1[i] + d > b2) b2 = f1[i] + d, i2 = i;
      // f2[i] is final for i < j; i == j (a zero third leg) is taken from f2[j] below.
      if (i < j && f2[i] + d > b3) b3 = f2[i] + d, i3 = i;
    }
    f2[j] = b2;
    a2[j] = i2;
    if (f2[j] > b3) b3 = f2[j], i3 = j;
    f3[j] = b3;
    a3[j] = i3;
  }
  DpTuple best;
  double top = -1;
  for (std::size_t j = 0; j < m; ++j) {
    const double v = f3[j] + after_km[idx[j]];
    if (v > top) {
      top = v;
      const std::size_t k2 = a3[j];
      best = {idx[a2[k2]], idx[k2], idx[j], v};
    }
  }
  return best;
}

double free_flight_ceiling_km(const TrackGeometry& g, const std::vector<double>& before_km,
                              const std::vector<double>& after_km, int leg_decimals,
                              double cylinder_radius_km) {
  // A candidate t1 <= t2 <= t3 scores leg(d(s, t1)) + leg(d(t1, t2)) + leg(d(t2, t3)) +
  // leg(d(t3, e)), summed in that order, with leg(x) = max(0, round(x) - cut) non-decreasing in
  // x and the start and finish the furthest fixes (candidate.cpp). Each leg here is that leg of
  // a distance at least as long, and floating-point addition is monotone in each operand, so the
  // sum of the maximising chain is >= every candidate's sum, as a double. f2[j]: the best first
  // two legs ending at turnpoint j; f3[j]: the best three (t3 = j; t2 = j is a zero third leg).
  const std::int64_t n = g.size();
  const double r = cylinder_radius_km;
  const auto leg = [&](double km, double cut) {
    return std::max(0.0, round_to(km, leg_decimals) - cut);
  };
  std::vector<double> f1(static_cast<std::size_t>(n)), f2(static_cast<std::size_t>(n));
  for (std::int64_t j = 0; j < n; ++j) f1[j] = leg(before_km[j], r);
  double best = 0;
  for (std::int64_t j = 0; j < n; ++j) {
    const Vec3& pj = g.point(j);
    double b2 = f1[j] + leg(0, 2 * r), b3 = -1;
    for (std::int64_t i = 0; i < j; ++i) {
      const double d = leg(g.upper_from_chord(chord_km(g.point(i), pj)), 2 * r);
      b2 = std::max(b2, f1[i] + d);
      b3 = std::max(b3, f2[i] + d);
    }
    f2[j] = b2;
    b3 = std::max(b3, b2 + leg(0, 2 * r));
    best = std::max(best, b3 + leg(after_km[j], r));
  }
  return best;
}

}  // namespace optiline::xc
