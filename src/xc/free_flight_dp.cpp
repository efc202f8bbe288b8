// Thinned free-flight dynamic program: the solver's first lower bound (see the header).
#include "xc/free_flight_dp.hpp"

#include <algorithm>

#include "xc/rules.hpp"

namespace optiline::xc {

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
  std::vector<double> f1(m), f2(m), f3(m);
  std::vector<std::size_t> a2(m), a3(m);
  for (std::size_t j = 0; j < m; ++j) f1[j] = before_km[idx[j]];
  for (std::size_t j = 0; j < m; ++j) {
    double b2 = -1, b3 = -1;
    std::size_t i2 = j, i3 = j;
    for (std::size_t i = 0; i <= j; ++i) {
      const double d = g.upper_from_chord(chord_km(g.point(idx[i]), g.point(idx[j])));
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
