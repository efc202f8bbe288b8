// Ski-line dynamic programming on OpenCL C 1.2: the paper's Algorithm 4 (R. Debski, "High-
// performance simulation-based algorithms for an alpine ski racer's trajectory optimization in
// heterogeneous computer systems", AMCS 24(3), 2014). The host launches ski_dp_row once per
// mesh row; the work items are the row's C^2 edges (i, j) and each loops over the C predecessor
// edges (k, i), so the launch boundary is the row-to-row barrier.
//
// The relaxation order and tie-breaks are those of src/ski/dp.hpp, which every backend shares:
// predecessors k ascending, strict less-than (ties: lowest k), infinite T skipped, every other
// predecessor simulated (as the serial closed-form loop does, so the counts agree too).
//
// The segment simulation is SKI.md section 1's cancellation-free closed form.
//
// The host prepends #defines that override the defaults below (CLBlast style).

#ifndef SKI_DRAG
#define SKI_DRAG 1  // 0: the course has k = 0, so the drag branches are compiled out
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
    s.vt = sqrt(fabs(a) / k);
    s.ekl = exp(k * l);
  } else {
    s.e = 1.0;
    s.l2 = 2.0 * l;
    s.vt = 0.0;
    s.ekl = 1.0;
  }
  s.a_l2 = a * s.l2;
  return s;
}

// atanh(z)/z for 0 <= z < 1/2 and atan(z)/z for z >= 0, without the 0/0 at z = 0.
inline real atanh_over(real z) {
  if (z < 1e-5) {
    const real z2 = z * z;
    return 1.0 + z2 * (1.0 / 3.0 + z2 * 0.2);
  }
  return atanh(z) / z;
}

inline real atan_over(real z) {
  if (z < 1e-5) {
    const real z2 = z * z;
    return 1.0 - z2 * (1.0 / 3.0 - z2 * 0.2);
  }
  return atan(z) / z;
}

// Time over the segment from entry speed v0 (m/s); INFINITY when the skier stops before its
// end. Writes the exit speed to *v1_out (0 when infeasible). The operations are those of the
// serial engine's closed_evaluate (src/ski/closed_form.hpp) in the same order, so both backends
// round alike wherever the math library does.
inline real segment_time(const Segment* s, real v0, real* v1_out) {
  const real w1 = v0 * v0 * s->e + s->a_l2;
  if (!(w1 > 0.0) || (v0 <= 0.0 && s->a <= 0.0)) {
    *v1_out = 0.0;
    return INFINITY;
  }
  const real v1 = sqrt(w1);
  *v1_out = v1;
  const real sum = v0 + v1;
#if SKI_DRAG
  if (s->k > 0.0) {
    if (s->a == 0.0) return s->l2 * v0 / (sum * v1);
    if (s->a > 0.0) {
      const real vt = s->vt;
      const real rho = s->e * (vt + v0) / (vt + v1);
      const real r = (vt + v0) / (vt + rho * v0);
      const real base = s->l2 * r / sum;
      const real z = s->k * vt * base;
      if (z < 0.5) return base * atanh_over(z);
      // Near z = 1 atanh is ill-conditioned: use the hyperbolic angle instead, with
      // atanh(x) = log1p(2x / (1 - x)) / 2 so that x near 1 is never formed.
      if (v0 < vt) {
        const real p0 = 0.5 * log1p(2.0 * v0 / (vt - v0));
        return (acosh(cosh(p0) * s->ekl) - p0) / (s->k * vt);
      }
      if (v0 > vt) {
        const real q0 = 0.5 * log1p(2.0 * vt / (v0 - vt));
        return (asinh(sinh(q0) * s->ekl) - q0) / (s->k * vt);
      }
      return s->l / vt;
    }
    const real w = s->vt;  // sqrt(-a / k)
    const real w2 = w * w;
    const real r = (w2 + v0 * v0) / (w2 + v0 * v1);
    const real base = s->l2 * r / sum;
    const real z = s->k * w * base;
    return base * atan_over(z);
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

// Turn factor f(cos delta) of paper eq. 29. Integer powers 1..8 (power_int > 0) by repeated
// multiplication and other powers by pow(), exactly as the serial engine's factor<kP>.
inline real turn_factor(real c, real upper, real lower, int power_int, real power) {
  if (c >= upper) return 1.0;
  if (!(c > lower)) return 0.0;
  if (power_int <= 0) return pow(c, power);
  real r = c;
  for (int b = 1; b < power_int; ++b) r *= c;
  return r;
}

// One DP row (paper Algorithm 4): edge (i, j) from node i of row r to node j of row r+1 takes
// the best of the predecessor edges (k, i) from row r-1 (first_row: from rest at the start).
// Global size (>= n_next, n_cur), local size (L, 1): one work group per node i.
// Layout: t_prev/v_prev[k * n_cur + i], t_out/v_out[i * n_next + j],
// back[back_off + i * n_next + j]; sims[sims_off + i] counts the simulations of node i's edges.
// Geometry as the serial engine computes it: unit vectors (dx/l, dy/l), cos(beta) = dy/l,
// cos(delta) = dot of the unit vectors, a = g sin(alpha) cos(beta) - g mu cos(alpha).
__kernel void ski_dp_row(__global const real* restrict x, const int off_prev, const int off_cur,
                         const int off_next, const int n_prev, const int n_cur, const int n_next,
                         const real y_prev, const real y_cur, const real y_next,
                         __global const real* restrict t_prev, __global const real* restrict v_prev,
                         __global real* restrict t_out, __global real* restrict v_out,
                         __global int* restrict back, const int back_off,
                         __global uint* restrict sims, const int sims_off, const int first_row,
                         const int no_elimination, const real g_sin_alpha,
                         const real g_mu_cos_alpha, const real k_drag, const real carry,
                         const real upper, const real lower, const int power_int,
                         const real power) {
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
    const real ux = dx / l, uy = dy / l;
    const Segment s = segment_make(l, g_sin_alpha * uy - g_mu_cos_alpha, k_drag);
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
      for (int k = 0; k < n_prev; ++k) {
        const real tk = t_prev[k * n_cur + i];
        if (!(tk < INFINITY)) continue;
        real f = 1.0;
        if (!no_elimination) {
          const real dxp = xi - x[off_prev + k];
          const real lp = sqrt(dxp * dxp + dyp * dyp);
          f = turn_factor((dxp / lp) * ux + (dyp / lp) * uy, upper, lower, power_int, power);
        }
        const real v0 = (carry * v_prev[k * n_cur + i]) * f;
        real v1;
        const real t = segment_time(&s, v0, &v1);
        ++n_sims;
        const real cand = tk + t;
        if (cand < best_t) {  // strict: ties keep the lowest k
          best_t = cand;
          best_v = v1;
          best_k = k;
        }
      }
    }
    t_out[i * n_next + j] = best_t;
    v_out[i * n_next + j] = best_v;
    back[back_off + i * n_next + j] = best_k;
  }
  counts[lid] = n_sims;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (lid == 0) {
    uint total = 0;
    const int n_local = (int)get_local_size(0);
    for (int q = 0; q < n_local; ++q) total += counts[q];
    atomic_add(&sims[sims_off + i], total);
  }
}
