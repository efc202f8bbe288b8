// Ski-line dynamic programming on OpenCL C 1.2: the paper's Algorithm 4 (R. Debski, "High-
// performance simulation-based algorithms for an alpine ski racer's trajectory optimization in
// heterogeneous computer systems", AMCS 24(3), 2014). The host launches ski_dp_row once per
// mesh row; the work items are the row's C^2 edges (i, j) and each loops over the C predecessor
// edges (k, i), so the launch boundary is the row-to-row barrier.
//
// The relaxation order and tie-breaks are those of src/ski/dp.hpp, which every backend shares:
// predecessors k ascending, strict less-than (ties: lowest k), infinite T skipped, and the
// predecessors whose turn factor is 0 (they all enter with v0 = 0) simulated once.
//
// The segment simulation is SKI.md section 1's cancellation-free closed form.
//
// The host prepends #defines that override the defaults below (CLBlast style).

#ifndef SKI_DRAG
#define SKI_DRAG 1  // 0: the course has k = 0, so the drag branches are compiled out
#endif
#ifndef SKI_NO_ELIMINATION
#define SKI_NO_ELIMINATION 0  // 1: turn factor f = 1 always (brachistochrone lower bound)
#endif
#ifndef SKI_MAX_WGS
#define SKI_MAX_WGS 256  // largest work-group size the host uses (local memory of the counters)
#endif

// The double kernel must round like the serial C++ code: no contraction of a*b+c into fma.
#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable

typedef double real;

// Per-edge constants of the closed form, hoisted out of the predecessor loop (the serial
// engine's ClosedSegment): E = exp(-2kl), L2 = -expm1(-2kl)/k (2l at k = 0).
typedef struct {
  real l, a, k;
  real e;     // exp(-2 k l)
  real l2;    // -expm1(-2 k l) / k, 2 l at k = 0
  real a_l2;  // a * l2
  real vt;    // sqrt(|a| / k): terminal speed (a > 0) or its analogue (a < 0); 0 if k or a is 0
  real ekl;   // exp(k l)
} Segment;

inline Segment segment_make(real l, real a, real k) {
  Segment s;
  s.l = l;
  s.a = a;
  s.k = k;
  if (k > 0.0) {
    s.e = exp(-2.0 * k * l);
    s.l2 = -expm1(-2.0 * k * l) / k;
    s.ekl = exp(k * l);
    s.vt = (a != 0.0) ? sqrt(fabs(a) / k) : 0.0;
  } else {
    s.e = 1.0;
    s.l2 = 2.0 * l;
    s.ekl = 1.0;
    s.vt = 0.0;
  }
  s.a_l2 = a * s.l2;
  return s;
}

// atanh(z)/z and atan(z)/z without the 0/0 at tiny z (series to z^6; error below z^8).
inline real atanh_over(real z) {
  if (z < 1e-3) {
    const real z2 = z * z;
    return 1.0 + z2 * (1.0 / 3.0 + z2 * (1.0 / 5.0 + z2 * (1.0 / 7.0)));
  }
  return atanh(z) / z;
}

inline real atan_over(real z) {
  if (z < 1e-3) {
    const real z2 = z * z;
    return 1.0 - z2 * (1.0 / 3.0 - z2 * (1.0 / 5.0 - z2 * (1.0 / 7.0)));
  }
  return atan(z) / z;
}

// Time over the segment from entry speed v0 (m/s); INFINITY when the skier stops before its
// end. Writes the exit speed to *v1_out (0 when infeasible).
inline real segment_time(const Segment* s, real v0, real* v1_out) {
  const real w1 = v0 * v0 * s->e + s->a_l2;
  if (!(w1 > 0.0) || (v0 == 0.0 && s->a <= 0.0)) {
    *v1_out = 0.0;
    return INFINITY;
  }
  const real v1 = sqrt(w1);
  *v1_out = v1;
  const real sum = v0 + v1;
#if SKI_DRAG
  if (s->k > 0.0) {
    if (s->a == 0.0) return s->l2 * v0 / (sum * v1);
    const real base = s->l2 / sum;
    const real vt = s->vt;
    if (s->a > 0.0) {
      const real rho = s->e * (vt + v0) / (vt + v1);
      const real r = (vt + v0) / (vt + rho * v0);
      const real z = s->k * vt * base * r;
      if (z < 0.5) return base * r * atanh_over(z);
      // Near z = 1 atanh is ill-conditioned: integrate in the hyperbolic angle instead.
      if (v0 < vt) {
        const real p0 = atanh(v0 / vt);
        return (acosh(cosh(p0) * s->ekl) - p0) / (s->k * vt);
      }
      if (v0 > vt) {
        const real q0 = atanh(vt / v0);
        return (asinh(sinh(q0) * s->ekl) - q0) / (s->k * vt);
      }
      return s->l / vt;
    }
    const real w2 = -s->a / s->k;
    const real r = (w2 + v0 * v0) / (w2 + v0 * v1);
    const real z = s->k * vt * base * r;
    return base * r * atan_over(z);
  }
#endif
  return s->l2 / sum;
}

// Batch evaluation of the segment function, for tests against SKI.md's vectors and a
// high-accuracy quadrature: in[4n] = (l, a, k, v0) per case, out[2n] = (t, v1).
__kernel void ski_segment_eval(const int n, __global const real* in, __global real* out) {
  const int q = get_global_id(0);
  if (q >= n) return;
  const Segment s = segment_make(in[4 * q], in[4 * q + 1], in[4 * q + 2]);
  real v1;
  const real t = segment_time(&s, in[4 * q + 3], &v1);
  out[2 * q] = t;
  out[2 * q + 1] = v1;
}

// Along-edge acceleration without drag: g (sin(alpha) cos(beta) - mu cos(alpha)).
inline real edge_acceleration(real g, real sin_alpha, real cos_alpha, real mu, real cos_beta) {
  return g * (sin_alpha * cos_beta - mu * cos_alpha);
}

// Turn factor f(cos delta) of paper eq. 29.
inline real turn_factor(real cos_delta, real upper, real lower, real power) {
  if (cos_delta >= upper) return 1.0;
  if (cos_delta > lower) return pow(cos_delta, power);
  return 0.0;
}

// One DP row (paper Algorithm 4): edge (i, j) from node i of row r to node j of row r+1 takes
// the best of the predecessor edges (k, i) from row r-1 (first_row: from rest at the start).
// Global size (>= n_next, n_cur), local size (L, 1): one work group per node i.
// Layout: t_prev/v_prev[k * n_cur + i], t_out/v_out/back[i * n_next + j].
// sims[i] accumulates the segment simulations run for node i.
__kernel void ski_dp_row(__global const real* restrict x, const int off_prev, const int off_cur,
                         const int off_next, const int n_prev, const int n_cur, const int n_next,
                         const real y_prev, const real y_cur, const real y_next,
                         __global const real* restrict t_prev, __global const real* restrict v_prev,
                         __global real* restrict t_out, __global real* restrict v_out,
                         __global int* restrict back, __global uint* restrict sims,
                         const int first_row, const real g, const real sin_alpha,
                         const real cos_alpha, const real mu, const real k_drag, const real carry,
                         const real upper, const real lower, const real power) {
  __local uint counts[SKI_MAX_WGS];
  const int j = get_global_id(0);
  const int i = get_global_id(1);
  const int lid = get_local_id(0);
  uint n_sims = 0;
  if (j < n_next) {
    const real xi = x[off_cur + i];
    const real dx = x[off_next + j] - xi;
    const real dy = y_next - y_cur;
    const real l = sqrt(dx * dx + dy * dy);
    const real cos_beta = dy / l;
    const Segment s =
        segment_make(l, edge_acceleration(g, sin_alpha, cos_alpha, mu, cos_beta), k_drag);
    real best_t = INFINITY;
    real best_v = 0.0;
    int best_k = -1;
    if (first_row) {
      real v1;
      const real t = segment_time(&s, 0.0, &v1);
      n_sims = 1;
      if (t < INFINITY) {
        best_t = t;
        best_v = v1;
        best_k = 0;
      }
    } else {
      const real dyp = y_cur - y_prev;
      // The predecessors with f = 0 all enter with v0 = 0: only the first with the least T can
      // win, so that one is simulated once after the loop (dp.hpp, eq. 30 where it is exact).
      real zero_t = INFINITY;
      int zero_k = -1;
      for (int k = 0; k < n_prev; ++k) {
        const real tk = t_prev[k * n_cur + i];
        if (!(tk < INFINITY)) continue;
        real f = 1.0;
#if !SKI_NO_ELIMINATION
        const real dxp = xi - x[off_prev + k];
        const real lp = sqrt(dxp * dxp + dyp * dyp);
        const real cos_delta = (dxp * dx + dyp * dy) / (lp * l);
        f = turn_factor(cos_delta, upper, lower, power);
        if (f == 0.0) {
          if (tk < zero_t) {
            zero_t = tk;
            zero_k = k;
          }
          continue;
        }
#endif
        const real v0 = carry * v_prev[k * n_cur + i] * f;
        real v1;
        const real t = segment_time(&s, v0, &v1);
        ++n_sims;
        const real cand = tk + t;
        if (cand < best_t) {
          best_t = cand;
          best_v = v1;
          best_k = k;
        }
      }
      if (zero_k >= 0) {
        real v1;
        const real t = segment_time(&s, 0.0, &v1);
        ++n_sims;
        const real cand = zero_t + t;
        // Evaluated in its place it would win ties against later predecessors only.
        if (cand < best_t || (cand == best_t && cand < INFINITY && zero_k < best_k)) {
          best_t = cand;
          best_v = v1;
          best_k = zero_k;
        }
      }
    }
    t_out[i * n_next + j] = best_t;
    v_out[i * n_next + j] = best_v;
    back[i * n_next + j] = best_k;
  }
  counts[lid] = n_sims;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (lid == 0) {
    uint total = 0;
    const int n_local = (int)get_local_size(0);
    for (int q = 0; q < n_local; ++q) total += counts[q];
    atomic_add(&sims[i], total);
  }
}
