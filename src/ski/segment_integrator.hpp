#pragma once
/** Adaptive Dormand-Prince RK45 integration of a segment in time (internal: the numeric model and
 *  the tests' high-precision oracle share it, instantiated for double and long double). */
#include <cmath>
#include <limits>

namespace optiline::ski::detail {

/** Integration outcome in the working precision T. */
template <typename T>
struct IntegratedSegment {
  T t_s = 0;
  T v1_mps = 0;
  bool feasible = false;
  long steps = 0;
};

/** Integrates ds/dt = v, dv/dt = a - k v^2 from (0, v0) until s = l (located by Newton steps on
 *  the step length) or v reaches 0 first (infeasible). Error per step is kept below rel_tol
 *  relative to the state's scale. */
template <typename T>
IntegratedSegment<T> integrate_segment(T l, T a, T k, T v0, T rel_tol) noexcept {
  IntegratedSegment<T> out;
  if (v0 <= 0 && a <= 0) return out;
  auto rhs = [&](T v) { return a - k * v * v; };
  // Dormand-Prince 5(4) coefficients.
  const T c21 = T(1) / 5;
  const T c31 = T(3) / 40, c32 = T(9) / 40;
  const T c41 = T(44) / 45, c42 = T(-56) / 15, c43 = T(32) / 9;
  const T c51 = T(19372) / 6561, c52 = T(-25360) / 2187, c53 = T(64448) / 6561, c54 = T(-212) / 729;
  const T c61 = T(9017) / 3168, c62 = T(-355) / 33, c63 = T(46732) / 5247, c64 = T(49) / 176,
          c65 = T(-5103) / 18656;
  const T b1 = T(35) / 384, b3 = T(500) / 1113, b4 = T(125) / 192, b5 = T(-2187) / 6784,
          b6 = T(11) / 84;
  const T e1 = T(71) / 57600, e3 = T(-71) / 16695, e4 = T(71) / 1920, e5 = T(-17253) / 339200,
          e6 = T(22) / 525, e7 = T(-1) / 40;
  // One step from (s, v) over h: new state and error estimate. The system is autonomous and s
  // does not appear on the right-hand side, so s's stages are the v stages.
  struct Step {
    T s, v, err_s, err_v;
  };
  auto step = [&](T s, T v, T h) {
    const T k1 = rhs(v), p1 = v;
    const T v2 = v + h * c21 * k1;
    const T k2 = rhs(v2);  // b2 = e2 = 0: k2 and v2 feed later stages only
    const T v3 = v + h * (c31 * k1 + c32 * k2);
    const T k3 = rhs(v3), p3 = v3;
    const T v4 = v + h * (c41 * k1 + c42 * k2 + c43 * k3);
    const T k4 = rhs(v4), p4 = v4;
    const T v5 = v + h * (c51 * k1 + c52 * k2 + c53 * k3 + c54 * k4);
    const T k5 = rhs(v5), p5 = v5;
    const T v6 = v + h * (c61 * k1 + c62 * k2 + c63 * k3 + c64 * k4 + c65 * k5);
    const T k6 = rhs(v6), p6 = v6;
    const T vn = v + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const T sn = s + h * (b1 * p1 + b3 * p3 + b4 * p4 + b5 * p5 + b6 * p6);
    const T k7 = rhs(vn), p7 = vn;
    const T ev = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const T es = h * (e1 * p1 + e3 * p3 + e4 * p4 + e5 * p5 + e6 * p6 + e7 * p7);
    return Step{sn, vn, es, ev};
  };
  T t = 0, s = 0, v = v0;
  const T acc = std::fabs(a) + k * v0 * v0;
  // Initial step: a small fraction of the time scale of the motion.
  T h = std::fmin(l / std::fmax(v0, std::sqrt(std::fabs(a) * l)), T(1)) * T(1e-3);
  if (!(h > 0)) h = T(1e-6);
  for (long iter = 0; iter < 10000000; ++iter) {
    Step st = step(s, v, h);
    const T scale_s = std::fmax(l, s);
    const T scale_v = std::fmax(std::fmax(std::fabs(v), std::fabs(st.v)), acc * h + T(1e-300));
    const T err = std::fmax(std::fabs(st.err_s) / scale_s, std::fabs(st.err_v) / scale_v) / rel_tol;
    if (!(err <= 1) || st.v <= 0) {
      // Too inaccurate, or the step passes the stopping point: retry smaller. A stop is reached
      // when even a negligible step cannot keep v > 0 before s reaches l.
      if (st.v <= 0 && st.s < l && h < T(1e-12) * (t + h)) return out;
      h *= (err <= 1) ? T(0.5) : std::fmax(T(0.1), T(0.9) * std::pow(err, T(-0.2)));
      continue;
    }
    ++out.steps;
    if (st.s >= l) {
      // Newton on the step length: s(h) = l, ds/dh = v(h).
      T hh = h, ss = st.s, vv = st.v;
      for (int n = 0; n < 60; ++n) {
        const T dh = (ss - l) / vv;
        hh -= dh;
        Step sn = step(s, v, hh);
        ss = sn.s;
        vv = sn.v;
        if (std::fabs(dh) <= std::numeric_limits<T>::epsilon() * 4 * (t + hh)) break;
      }
      out.t_s = t + hh;
      out.v1_mps = vv;
      out.feasible = vv > 0;
      return out;
    }
    t += h;
    s = st.s;
    v = st.v;
    h *= std::fmin(T(5), T(0.9) * std::pow(std::fmax(err, T(1e-10)), T(-0.2)));
  }
  return out;
}

}  // namespace optiline::ski::detail
