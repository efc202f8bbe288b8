#pragma once
/** TrackGeometry::upper_from_chord of two chords at once (SSE2) or four (AVX2, where the
 *  processor has it: the build targets plain x86-64, so callers choose at run time). Each lane
 *  does the scalar code's operations in its order (SSE2 and AVX2 without FMA are the scalar
 *  IEEE arithmetic), so every lane is the same double as the scalar upper_from_chord; a chord
 *  past the series' range (a quarter of the radius) goes through the scalar function. Used by
 *  the node bounds (node_bounds.cpp) and the thinned free-flight DP (free_flight_dp.cpp). */
#include "xc/box_tree.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define OPTILINE_XC_AVX2 1
#endif

namespace optiline::xc {

#if defined(__SSE2__)
/** TrackGeometry::upper_from_chord of both lanes. */
class Upper2 {
 public:
  explicit Upper2(const TrackGeometry& g) noexcept
      : g_(g),
        limit_(_mm_set1_pd(g.bound_radius_km() / 4)),
        inv_r2_(_mm_set1_pd(g.bound_inv_r2())),
        rel_(_mm_set1_pd(1 + g.bound_upper_rel())) {}
  __m128d operator()(__m128d chord) const noexcept {
    if (_mm_movemask_pd(_mm_cmplt_pd(chord, limit_)) != 3) {
      alignas(16) double v[2];
      _mm_store_pd(v, chord);
      return _mm_set_pd(g_.upper_from_chord(v[1]), g_.upper_from_chord(v[0]));
    }
    const __m128d q = _mm_mul_pd(_mm_mul_pd(chord, chord), inv_r2_);
    const __m128d series = _mm_add_pd(_mm_add_pd(_mm_set1_pd(1.0), _mm_mul_pd(q, k1())),
                                      _mm_mul_pd(_mm_mul_pd(q, q), k2()));
    return _mm_add_pd(_mm_mul_pd(_mm_mul_pd(chord, series), rel_), _mm_set1_pd(1e-9));
  }

 private:
  static __m128d k1() noexcept { return _mm_set1_pd(1.0 / 24); }
  static __m128d k2() noexcept { return _mm_set1_pd(3.0 / 640 * 1.001); }
  const TrackGeometry& g_;
  __m128d limit_, inv_r2_, rel_;
};

#endif

#if OPTILINE_XC_AVX2
#define OPTILINE_AVX2_FN __attribute__((target("avx2")))

/** Upper2 of four lanes. */
OPTILINE_AVX2_FN inline __m256d upper4(const TrackGeometry& g, __m256d chord) noexcept {
  if (_mm256_movemask_pd(
          _mm256_cmp_pd(chord, _mm256_set1_pd(g.bound_radius_km() / 4), _CMP_LT_OS)) != 15) {
    alignas(32) double v[4];
    _mm256_store_pd(v, chord);
    return _mm256_set_pd(g.upper_from_chord(v[3]), g.upper_from_chord(v[2]),
                         g.upper_from_chord(v[1]), g.upper_from_chord(v[0]));
  }
  const __m256d q = _mm256_mul_pd(_mm256_mul_pd(chord, chord), _mm256_set1_pd(g.bound_inv_r2()));
  const __m256d series =
      _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(q, _mm256_set1_pd(1.0 / 24))),
                    _mm256_mul_pd(_mm256_mul_pd(q, q), _mm256_set1_pd(3.0 / 640 * 1.001)));
  return _mm256_add_pd(
      _mm256_mul_pd(_mm256_mul_pd(chord, series), _mm256_set1_pd(1 + g.bound_upper_rel())),
      _mm256_set1_pd(1e-9));
}

#endif

}  // namespace optiline::xc
