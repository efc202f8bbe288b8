#pragma once
/** The closed-form segment evaluation, inline so the DP's predecessor loop can use it without a
 *  call (internal to src/ski; the public entry points are in segment_model.hpp). */
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "ski/segment_model.hpp"

namespace optiline::ski {

/** 1 / (2n + 1) for n = 0..14: the coefficients of atanh(y) / y = sum y^(2n) / (2n + 1). */
inline constexpr std::array<double, 15> kAtanhSeries = [] {
  std::array<double, 15> c{};
  for (std::size_t n = 0; n < c.size(); ++n) c[n] = 1.0 / static_cast<double>(2 * n + 1);
  return c;
}();

/** atanh(z)/z for 0 <= z < 1/2 without a library call, so the DP's predecessor loop vectorises.
 *  One argument halving, atanh(z) = 2 atanh(y) with y = z / (1 + sqrt(1 - z^2)) <= 0.268, then
 *  the series kAtanhSeries in u = y^2 to n = 14 by Horner's rule (next term < 4e-18 relative).
 *  No 0/0 at z = 0. */
[[gnu::always_inline]] inline double atanh_over(double z) noexcept {
  const double inv_h = 1 / (1 + std::sqrt(1 - z * z));
  const double y = z * inv_h;
  const double u = y * y;
  double p = kAtanhSeries.back();
#pragma GCC unroll 14
  for (std::size_t n = kAtanhSeries.size() - 1; n-- > 0;) p = p * u + kAtanhSeries[n];
  return (2 * inv_h) * p;
}

/** L2 R / s of the a > 0, k > 0 case with a single division: with rho = E (vt + v0) / (vt + v1),
 *  R = (vt + v0) / (vt + rho v0) = (vt + v0) (vt + v1) / (vt (vt + v1) + E (vt + v0) v0); every
 *  term is positive, so nothing cancels. */
[[gnu::always_inline]] inline double drag_base(double e, double l2, double vt, double v0, double v1,
                                               double s) noexcept {
  const double sum0 = vt + v0, sum1 = vt + v1;
  return l2 * sum0 * sum1 / (s * (vt * sum1 + e * sum0 * v0));
}

/** atan(z)/z for z >= 0. */
inline double atan_over(double z) noexcept {
  if (z < 1e-5) {
    const double z2 = z * z;
    return 1 - z2 * (1.0 / 3 - z2 * 0.2);
  }
  return std::atan(z) / z;
}

/** ClosedSegment::evaluate, inline. */
inline SegmentResult closed_evaluate(const ClosedSegment& c, double v0) noexcept {
  const double e = c.e, l2 = c.l2, a_l2 = c.a_l2, k_per_m = c.k_per_m, a_mps2 = c.a_mps2;
  const double vt_mps = c.vt_mps, l_m = c.l_m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SegmentResult r;
  const double w1 = v0 * v0 * e + a_l2;
  if (!(w1 > 0) || (v0 <= 0 && a_mps2 <= 0)) {
    r.t_s = kInf;
    return r;
  }
  const double v1 = std::sqrt(w1);
  const double s = v0 + v1;
  r.v1_mps = v1;
  r.feasible = true;
  if (k_per_m <= 0) {
    r.t_s = l2 / s;  // = (v1 - v0) / a, and l / v0 at a = 0
  } else if (a_mps2 == 0) {
    r.t_s = l2 * v0 / (s * v1);
  } else if (a_mps2 > 0) {
    const double vt = vt_mps;
    const double base = drag_base(e, l2, vt, v0, v1, s);
    const double z = k_per_m * vt * base;
    if (z < 0.5) {
      r.t_s = base * atanh_over(z);
      return r;
    }
    const double ekl = std::exp(k_per_m * l_m);
    if (v0 < vt) {
      // atanh(x) = log1p(2x / (1 - x)) / 2 with x = v0 / vt, without forming x near 1.
      const double p0 = 0.5 * std::log1p(2 * v0 / (vt - v0));
      r.t_s = (std::acosh(std::cosh(p0) * ekl) - p0) / (k_per_m * vt);
    } else if (v0 > vt) {
      const double q0 = 0.5 * std::log1p(2 * vt / (v0 - vt));
      r.t_s = (std::asinh(std::sinh(q0) * ekl) - q0) / (k_per_m * vt);
    } else {
      r.t_s = l_m / vt;
    }
  } else {
    const double w = vt_mps;  // sqrt(-a / k)
    const double w2 = w * w;
    const double big_r = (w2 + v0 * v0) / (w2 + v0 * v1);
    const double base = l2 * big_r / s;
    const double z = k_per_m * w * base;
    r.t_s = base * atan_over(z);
  }
  return r;
}

}  // namespace optiline::ski
