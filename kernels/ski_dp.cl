// Ski-line dynamic programming on OpenCL C 1.2: the paper's Algorithm 4 (R. Debski, "High-
// performance simulation-based algorithms for an alpine ski racer's trajectory optimization in
// heterogeneous computer systems", AMCS 24(3), 2014). The host launches ski_dp_row once per
// mesh row; the work items cover the row's C^2 edges (i, j) and each loops over the C
// predecessor edges (k, i), so the launch boundary is the row-to-row barrier.
//
// Each work item evaluates VW consecutive edges (i, j0 .. j0+VW-1) with explicit vector types
// (CLBlast's VWM idea): on a CPU driver (PoCL) that is one AVX/AVX-512 lane per edge, whatever
// the driver's own work-item vectoriser manages; on a GPU VW = 1 is the natural choice.
//
// The relaxation order and tie-breaks are those of src/ski/dp.hpp, which every backend shares:
// predecessors k ascending, strict less-than (ties: lowest k), infinite T skipped, every other
// predecessor simulated (as the serial closed-form loop does, so the counts agree too). The
// arithmetic is the serial engine's, operation by operation (src/ski/dp.cpp, closed_form.hpp),
// and FP contraction is off, so the line is the same and times agree to the last bits wherever
// the math library agrees.
//
// The host prepends #defines that override the defaults below (CLBlast style).

#ifndef VW
#define VW 8  // edges per work item: 1, 2, 4, 8 or 16
#endif
#ifndef SKI_DRAG
#define SKI_DRAG 1  // 0: every segment has k = 0, so the drag branches are compiled out
#endif
#ifndef SKI_SUB_CHORDS
#define SKI_SUB_CHORDS 4  // sub-chords of a terrain segment where the ground bends (kSubChords)
#endif
#ifndef SKI_FLOAT
#define SKI_FLOAT 0  // 1: single precision (the named "float" option), no cl_khr_fp64 needed
#endif

#pragma OPENCL FP_CONTRACT OFF
#if !SKI_FLOAT
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#endif

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)

#if SKI_FLOAT
typedef float real;  // the float kernel: twice the lanes; the host re-times the line in double
#define REAL_V float
#define MASK_T int
#else
typedef double real;
#define REAL_V double
#define MASK_T long
#endif
#define R(x) ((real)(x))  // literals in the kernel's precision

#if VW == 1
typedef real realv;
typedef MASK_T maskv;
#define MASK(c) (-(MASK_T)(c))  // scalar comparisons give 1/0; make them -1/0 like vectors
#define ANY(c) (c)
#define LOADV(p) (*(p))
#define STOREV(v, p) (*(p) = (v))
#define LANES ((MASK_T)0)
#define TO_INT(m) ((int)(m))
#define TO_REAL(m) ((real)(m))
#else
typedef CAT(REAL_V, VW) realv;
typedef CAT(MASK_T, VW) maskv;
#define MASK(c) (c)
#define ANY(c) any(c)
#define LOADV(p) CAT(vload, VW)(0, (p))
#define STOREV(v, p) CAT(vstore, VW)((v), 0, (p))
#define TO_INT(m) CAT(convert_int, VW)(m)
#define TO_REAL(m) CAT(CAT(convert_, REAL_V), VW)(m)
#define LANES_(t) CAT(t, VW)
#if VW == 2
#define LANES ((LANES_(MASK_T))(0, 1))
#elif VW == 4
#define LANES ((LANES_(MASK_T))(0, 1, 2, 3))
#elif VW == 8
#define LANES ((LANES_(MASK_T))(0, 1, 2, 3, 4, 5, 6, 7))
#elif VW == 16
#define LANES ((LANES_(MASK_T))(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))
#else
#error "VW must be 1, 2, 4, 8 or 16"
#endif
#endif

// Per-edge constants of the closed form, hoisted out of the predecessor loop (the serial
// engine's ClosedSegment): E = exp(-2kl), L2 = -expm1(-2kl)/k (2l at k = 0).
typedef struct {
  realv l, a, k;
  realv e;     // exp(-2 k l)
  realv l2;    // -expm1(-2 k l) / k, 2 l at k = 0
  realv a_l2;  // a * l2
  realv vt;    // sqrt(|a| / k): terminal speed (a > 0) or its analogue (a < 0); 0 at k = 0
  realv ekl;   // exp(k l)
  realv t_rest, v1_rest;  // segment_time(v0 = 0), filled by segment_prepare_rest
} Segment;

inline Segment segment_make(realv l, realv a, realv k) {
  Segment s;
  s.l = l;
  s.a = a;
  s.k = k;
  s.e = (realv)(1.0);
  s.l2 = R(2.0) * l;
  s.vt = (realv)(0.0);
  s.ekl = (realv)(1.0);
#if SKI_DRAG
  const maskv drag = MASK(k > R(0.0));
  if (ANY(drag)) {
    s.e = select(s.e, exp(-R(2.0) * k * l), drag);
    s.l2 = select(s.l2, -expm1(-R(2.0) * k * l) / k, drag);
    s.vt = select(s.vt, sqrt(fabs(a) / k), drag);
    s.ekl = select(s.ekl, exp(k * l), drag);
  }
#endif
  s.a_l2 = a * s.l2;
  s.t_rest = (realv)INFINITY;
  s.v1_rest = (realv)(0.0);
  return s;
}

// atanh(z)/z for 0 <= z < 1/2 and atan(z)/z for z >= 0, without the 0/0 at z = 0.
inline realv atanh_over(realv z) {
  const realv z2 = z * z;
  return select(atanh(z) / z, R(1.0) + z2 * (R(1.0) / R(3.0) + z2 * R(0.2)), MASK(z < R(1e-5)));
}

inline realv atan_over(realv z) {
  const realv z2 = z * z;
  return select(atan(z) / z, R(1.0) - z2 * (R(1.0) / R(3.0) - z2 * R(0.2)), MASK(z < R(1e-5)));
}

// Time over each lane's segment from entry speed v0 (m/s); INFINITY where the skier stops
// before the end. Writes the exit speeds to *v1_out (0 where infeasible). Lane by lane the
// operations are those of the serial engine's closed_evaluate (src/ski/closed_form.hpp); the
// branches become selects, and a branch is evaluated only when some lane takes it.
inline realv segment_time_impl(const Segment* s, realv v0, realv* v1_out, const int rest_known) {
  const realv w1 = v0 * v0 * s->e + s->a_l2;
  const maskv ok = MASK(w1 > R(0.0)) & ~(MASK(v0 <= R(0.0)) & MASK(s->a <= R(0.0)));
  const realv v1 = sqrt(w1);
  const realv sum = v0 + v1;
  realv t = s->l2 / sum;  // k = 0: (v1 - v0) / a, and l / v0 at a = 0
#if SKI_DRAG
  const maskv drag = MASK(s->k > R(0.0)) & ok;
  if (ANY(drag)) {
    const realv k = s->k, vt = s->vt;
    const maskv a_zero = drag & MASK(s->a == R(0.0));
    const maskv a_pos = drag & MASK(s->a > R(0.0));
    const maskv a_neg = drag & MASK(s->a < R(0.0));
    t = select(t, s->l2 * v0 / (sum * v1), a_zero);
    if (ANY(a_pos)) {
      const realv rho = s->e * (vt + v0) / (vt + v1);
      const realv r = (vt + v0) / (vt + rho * v0);
      const realv base = s->l2 * r / sum;
      const realv z = k * vt * base;
      const maskv small = MASK(z < R(0.5));
      // A start from rest (v0 = 0: a sharp turn, turn factor 0) is the common case of z >= 1/2;
      // its value is the same for every predecessor and was computed once per edge.
      const maskv big = a_pos & ~small & (rest_known ? ~MASK(v0 == R(0.0)) : (maskv)(-1));
      realv tp = (realv)(0.0);
      if (ANY(a_pos & small)) tp = base * atanh_over(z);
      if (ANY(big)) {
        // Near z = 1 atanh is ill-conditioned: use the hyperbolic angle instead, with
        // atanh(x) = log1p(2x / (1 - x)) / 2 so that x near 1 is never formed.
        const maskv below = MASK(v0 < vt), above = MASK(v0 > vt);
        realv tb = s->l / vt;  // at terminal speed
        if (ANY(big & below)) {
          const realv p0 = R(0.5) * log1p(R(2.0) * v0 / (vt - v0));
          tb = select(tb, (acosh(cosh(p0) * s->ekl) - p0) / (k * vt), below);
        }
        if (ANY(big & above)) {
          const realv q0 = R(0.5) * log1p(R(2.0) * vt / (v0 - vt));
          tb = select(tb, (asinh(sinh(q0) * s->ekl) - q0) / (k * vt), above);
        }
        tp = select(tp, tb, big);
      }
      t = select(t, tp, a_pos);
    }
    if (ANY(a_neg)) {
      const realv w = vt;  // sqrt(-a / k)
      const realv w2 = w * w;
      const realv r = (w2 + v0 * v0) / (w2 + v0 * v1);
      const realv base = s->l2 * r / sum;
      const realv z = k * w * base;
      t = select(t, base * atan_over(z), a_neg);
    }
  }
#endif
  *v1_out = select((realv)(0.0), v1, ok);
  return select((realv)INFINITY, t, ok);
}

// The full evaluation, every lane on its own.
inline realv segment_time(const Segment* s, realv v0, realv* v1_out) {
  return segment_time_impl(s, v0, v1_out, 0);
}

// An edge timed on its sub-chords (surface_arrival): t0 + t1 + t2 + ..., each part entered at
// the last one's exit speed, added in that order as the serial engine adds them.
inline realv sub_chord_arrival(const Segment* sub, realv t0, realv v0, realv* v1_out) {
  realv ts = t0, vs = v0;
  for (int p = 0; p < SKI_SUB_CHORDS; ++p) {
    realv vn;
    ts = ts + segment_time(&sub[p], vs, &vn);
    vs = vn;
  }
  *v1_out = vs;
  return ts;
}

// Fills t_rest / v1_rest: the full evaluation at v0 = 0, once per edge.
inline void segment_prepare_rest(Segment* s) {
  realv v1;
  s->t_rest = segment_time(s, (realv)(0.0), &v1);
  s->v1_rest = v1;
}

// segment_time for the DP's predecessor loop: the v0 = 0 lanes are taken from the per-edge
// values, bit for bit what evaluating them gives (segment_time is a function of the segment
// and v0 alone), so the costly z >= 1/2 branch runs only for lanes that really need it.
inline realv segment_time_dp(const Segment* s, realv v0, realv* v1_out) {
  realv v1;
  const realv t = segment_time_impl(s, v0, &v1, 1);
  const maskv rest = MASK(v0 == R(0.0));
  *v1_out = select(v1, s->v1_rest, rest);
  return select(t, s->t_rest, rest);
}

// Batch evaluation of the segment function, for tests against the vectors of the closed form
// (src/ski/README.md §Test oracles) and a high-accuracy quadrature. Structure of arrays, n a
// multiple of VW: (l, a, k, v0) -> (t, v1).
__kernel void ski_segment_eval(__global const real* l, __global const real* a,
                               __global const real* k, __global const real* v0,
                               __global real* t_out, __global real* v1_out) {
  const int q = get_global_id(0) * VW;
  const Segment s = segment_make(LOADV(l + q), LOADV(a + q), LOADV(k + q));
  realv v1;
  const realv t = segment_time(&s, LOADV(v0 + q), &v1);
  STOREV(t, t_out + q);
  STOREV(v1, v1_out + q);
}

// Turn factor f(cos delta) of paper eq. 29. Integer powers 1..8 (power_int > 0) by repeated
// multiplication and other powers by pow(), exactly as the serial engine's factor<kP>.
inline realv turn_factor(realv c, real upper, real lower, int power_int, real power) {
  realv r;
  if (power_int > 0) {
    r = c;
    for (int b = 1; b < power_int; ++b) r *= c;
  } else {
    r = pow(c, (realv)power);
  }
  r = select(r, (realv)(0.0), ~MASK(c > lower));
  return select(r, (realv)(1.0), MASK(c >= upper));
}

// Speed leaving node B under the radius turn model (src/ski/turn_model.hpp, RadiusRule, whose
// operations these are one by one): s the sine of the turn, chord2 = |AC|^2; carved when the
// Menger radius |AC| / (2|s|) >= R_min (s^2 q <= chord2, q = 4 R_min^2); the speed is capped at
// sqrt(a R) with a = a_carved (+inf without a lateral limit) or a_skid (0: the skier stops).
inline realv radius_entry(realv cv, realv s, realv chord2, real q, real a_carved, real a_skid) {
  const maskv carved = MASK(s * s * q <= chord2);
  const realv den = R(2.0) * fabs(s);
  const realv radius = select((realv)INFINITY, sqrt(chord2) / den, MASK(den > R(0.0)));
  const realv a = select((realv)a_skid, (realv)a_carved, carved);
  const realv cap = sqrt(a * radius);
  return select(cap, cv, MASK(cv < cap));
}

// atan(t), t >= 0, as CarveRule::carve_atan (src/ski/turn_model.hpp): two half-angle reductions,
// then the odd Taylor series to t^23, the same operations in the same order.
inline realv carve_atan(realv t) {
  const realv t1 = t / (R(1.0) + sqrt(R(1.0) + t * t));
  const realv t2 = t1 / (R(1.0) + sqrt(R(1.0) + t1 * t1));
  const realv z = t2 * t2;
  realv p = (realv)R(-1.0 / 23);
  p = p * z + R(1.0 / 21);
  p = p * z - R(1.0 / 19);
  p = p * z + R(1.0 / 17);
  p = p * z - R(1.0 / 15);
  p = p * z + R(1.0 / 13);
  p = p * z - R(1.0 / 11);
  p = p * z + R(1.0 / 9);
  p = p * z - R(1.0 / 7);
  p = p * z + R(1.0 / 5);
  p = p * z - R(1.0 / 3);
  p = p * z + R(1.0);
  return R(4.0) * t2 * p;
}

// exp(-x), x >= 0, as CarveRule::carve_exp_neg: Taylor series of exp(-x / 64) to degree 12,
// squared six times.
inline realv carve_exp_neg(realv x) {
  const realv y = -x * R(1.0 / 64);
  realv p = (realv)R(1.0 / 479001600);
  p = p * y + R(1.0 / 39916800);
  p = p * y + R(1.0 / 3628800);
  p = p * y + R(1.0 / 362880);
  p = p * y + R(1.0 / 40320);
  p = p * y + R(1.0 / 5040);
  p = p * y + R(1.0 / 720);
  p = p * y + R(1.0 / 120);
  p = p * y + R(1.0 / 24);
  p = p * y + R(1.0 / 6);
  p = p * y + R(0.5);
  p = p * y + R(1.0);
  p = p * y + R(1.0);
  p *= p;
  p *= p;
  p *= p;
  p *= p;
  p *= p;
  p *= p;
  return p;
}

// Speed leaving node B under the carve turn model (src/ski/turn_model.hpp, CarveRule::turn, whose
// operations these are one by one): s, c the cross and dot of the unit directions, chord2 = |AC|^2;
// the deflection's carved share loses mu h per radian (the turn's load on friction), the rest
// skid_mu per radian.
inline realv carve_entry(realv cv, realv s, realv c, realv chord2, real k_ski, real a_lat,
                         real mu, real g_cos, real skid_mu) {
  const realv as = fabs(s);
  const realv delta = R(2.0) * carve_atan(as / (R(1.0) + c));
  const realv kappa = R(2.0) * as / sqrt(chord2);
  const realv w = cv * cv;
  const realv kl_lat = a_lat / w;
  const realv kc = select((realv)k_ski, kl_lat, MASK(kl_lat < k_ski));
  const realv excess = select((realv)R(0.0), kappa - kc, MASK(kappa > kc));
  const realv share = select((realv)R(0.0), excess / kappa, MASK(kappa > R(0.0)));
  const realv carved = R(1.0) - share;
  const realv kl = kappa - excess;
  const realv wk = w * kl;
  const realv h = wk / (sqrt(g_cos * g_cos + wk * wk) + g_cos);
  const realv skid = skid_mu * share * delta;
  const realv loss = mu * carved * h * delta + skid;
  return cv * carve_exp_neg(loss);
}

// One DP row (paper Algorithm 4): edge (i, j) from node i of row r to node j of row r+1 takes
// the best of the predecessor edges (k, i) from row r-1 (first_row: from rest at the start).
// Global size (stride_next / VW, >= n_cur). Rows of x are padded to a multiple of VW.
// Predecessor values (written by the previous launch): t_prev, cv_prev (= carry * V),
// ux_prev, uy_prev (unit direction) at [k * stride_cur + i]. Outputs at [i * stride_next + j];
// back-pointers at back[back_off + i * stride_next + j]; sims[sims_off + i] counts node i's
// simulations. Geometry as the serial engine computes it: unit vectors (dx/l, dy/l),
// cos(beta) = dy/l, cos(delta) = dot of the unit vectors, a = g sin(alpha) cos(beta) - g mu
// cos(alpha).
__kernel void ski_dp_row(
    __global const real* restrict x, const int off_cur, const int off_next, const int n_prev,
    const int n_cur, const int n_next, const int stride_cur, const int stride_next,
    const real y_cur, const real y_next, __global const real* restrict t_prev,
    __global const real* restrict cv_prev, __global const real* restrict ux_prev,
    __global const real* restrict uy_prev, __global real* restrict t_out,
    __global real* restrict cv_out, __global real* restrict ux_out,
    __global real* restrict uy_out, __global int* restrict back, const int back_off,
    __global uint* restrict sims, const int sims_off, const int first_row, const int no_elimination,
    const real g_sin_alpha, const real g_mu_cos_alpha, const real k_drag, const real carry,
    const real upper, const real lower, const int power_int, const real power,
    const int turn_model, const int off_prev, const real y_prev, const real radius_q,
    const real a_carved, const real a_skid, const real carve_k_ski, const real carve_a_lat,
    const real carve_mu, const real carve_g_cos, const real carve_skid_mu,
    // A terrain course (src/ski/README.md §Terrain): the ground's height and unit normal at every
    // node (x's layout), the edges' z directions, g and mu; terrain = 0 reads none of them.
    const int terrain, __global const real* restrict z, __global const real* restrict gnx,
    __global const real* restrict gny, __global const real* restrict gnz,
    __global const real* restrict uz_prev, __global real* restrict uz_out, const real g,
    const real mu,
    // Terrain edges timed on sub-chords (surface_path): part p of edge o at
    // [p * n_cur * stride_next + o], its length (0 for every part of an edge on its chord alone)
    // and acceleration, written by the host for this row.
    __global const real* restrict sub_l, __global const real* restrict sub_a) {
  const int j0 = get_global_id(0) * VW;
  const int i = get_global_id(1);
  if (i >= n_cur) return;  // padding of the i range (no barrier below, so this is allowed)
  const real xi = x[off_cur + i];
  const realv xc = LOADV(x + off_next + j0);
  const realv dx = xc - xi;
  const real dy = y_next - y_cur;
  realv l, uz = (realv)(0.0), zc = (realv)(0.0), acc;
  if (terrain) {  // surface_segment: the 3-D chord, g (-uz) - g mu (mean nz)
    zc = LOADV(z + off_next + j0);
    const realv dz = zc - z[off_cur + i];
    l = sqrt(dx * dx + dy * dy + dz * dz);
    uz = dz / l;
    acc = g * (-uz) - g * mu * ((real)0.5 * (gnz[off_cur + i] + LOADV(gnz + off_next + j0)));
  } else {
    l = sqrt(dx * dx + dy * dy);
  }
  const realv ux = dx / l, uy = dy / l;
  if (!terrain) acc = g_sin_alpha * uy - g_mu_cos_alpha;
  Segment s = segment_make(l, acc, (realv)k_drag);
  // The lanes whose edge is timed on sub-chords, and those sub-chords' constants.
  maskv split = (maskv)(0);
  Segment sub[SKI_SUB_CHORDS];
  if (terrain) {
    const int o = i * stride_next + j0, row_cells = n_cur * stride_next;
    split = MASK(LOADV(sub_l + o) > R(0.0));
    if (ANY(split)) {
      for (int p = 0; p < SKI_SUB_CHORDS; ++p)
        sub[p] = segment_make(LOADV(sub_l + p * row_cells + o), LOADV(sub_a + p * row_cells + o),
                              (realv)k_drag);
    }
  }
  const int any_split = ANY(split) ? 1 : 0;
  realv best_t = (realv)INFINITY;
  realv best_v = (realv)(0.0);
  maskv best_k = (maskv)(-1);
  uint evaluated = 0;
  if (first_row) {
    realv v1;
    realv t = segment_time(&s, (realv)(0.0), &v1);
    if (any_split) {
      realv vs;
      const realv ts = sub_chord_arrival(sub, (realv)(0.0), (realv)(0.0), &vs);
      t = select(t, ts, split);
      v1 = select(v1, vs, split);
    }
    evaluated = 1;
    const maskv ok = MASK(t < INFINITY);
    best_t = t;
    best_v = v1;
    best_k = select(best_k, (maskv)0, ok);
  } else {
    segment_prepare_rest(&s);
    const real day = y_next - y_prev;
    const real day2 = day * day;
    for (int k = 0; k < n_prev; ++k) {
      const int p = k * stride_cur + i;
      const real tk = t_prev[p];
      if (!(tk < INFINITY)) continue;
      realv v0;
      if (terrain && !no_elimination) {  // surface_turn at node i, the rules on the 3-D turn
        const real upx = ux_prev[p], upy = uy_prev[p], upz = uz_prev[p];
        const realv cx = upy * uz - upz * uy, cy = upz * ux - upx * uz, cz = upx * uy - upy * ux;
        const realv st = gnx[off_cur + i] * cx + gny[off_cur + i] * cy + gnz[off_cur + i] * cz;
        const realv ct = upx * ux + upy * uy + upz * uz;
        const realv dax = xc - x[off_prev + k], daz = zc - z[off_prev + k];
        const realv ch = dax * dax + day2 + daz * daz;
        if (turn_model == 1) {
          v0 = radius_entry((realv)cv_prev[p], st, ch, radius_q, a_carved, a_skid);
        } else if (turn_model == 2) {
          v0 = carve_entry((realv)cv_prev[p], st, ct, ch, carve_k_ski, carve_a_lat, carve_mu,
                           g * gnz[off_cur + i], carve_skid_mu);
        } else {
          v0 = cv_prev[p] * turn_factor(ct, upper, lower, power_int, power);
        }
      } else if (turn_model == 1 && !no_elimination) {
        const realv dax = xc - x[off_prev + k];
        v0 = radius_entry((realv)cv_prev[p], ux_prev[p] * uy - uy_prev[p] * ux,
                          dax * dax + day2, radius_q, a_carved, a_skid);
      } else if (turn_model == 2 && !no_elimination) {
        const realv dax = xc - x[off_prev + k];
        v0 = carve_entry((realv)cv_prev[p], ux_prev[p] * uy - uy_prev[p] * ux,
                         ux_prev[p] * ux + uy_prev[p] * uy, dax * dax + day2, carve_k_ski,
                         carve_a_lat, carve_mu, carve_g_cos, carve_skid_mu);
      } else {
        realv f = (realv)(1.0);
        if (!no_elimination)
          f = turn_factor(ux_prev[p] * ux + uy_prev[p] * uy, upper, lower, power_int, power);
        v0 = cv_prev[p] * f;
      }
      realv v1;
      const realv t = segment_time_dp(&s, v0, &v1);
      ++evaluated;
      realv cand = tk + t;
      if (any_split) {
        realv vs;
        const realv ts = sub_chord_arrival(sub, (realv)tk, v0, &vs);
        cand = select(cand, ts, split);
        v1 = select(v1, vs, split);
      }
      const maskv better = MASK(cand < best_t);  // strict: ties keep the lowest k
      best_t = select(best_t, cand, better);
      best_v = select(best_v, v1, better);
      best_k = select(best_k, (maskv)k, better);
    }
  }
  // Lanes past the row's end (padding) hold no edge.
  const maskv valid = MASK((maskv)j0 + LANES < (maskv)n_next);
  best_t = select((realv)INFINITY, best_t, valid);
  const int o = i * stride_next + j0;
  STOREV(best_t, t_out + o);
  STOREV(carry * best_v, cv_out + o);
  STOREV(ux, ux_out + o);
  STOREV(uy, uy_out + o);
  if (terrain) STOREV(uz, uz_out + o);
  STOREV(TO_INT(select((maskv)(-1), best_k, valid)), back + back_off + o);
  if (j0 == 0) sims[sims_off + i] = evaluated * (uint)n_next;
}

// Throughput probe for the benchmark (tests/bench/ski_opencl_bench.cpp): the segment function
// alone, per_item entry speeds (steps of dv m/s) on VW segments per work item, summed so nothing
// is optimised away. Measures the machine's cost of one simulation as the DP's kernel vectorises it.
__kernel void ski_segment_throughput(const int per_item, const real l, const real a,
                                     const real k, const real dv, __global real* out) {
  const int q = get_global_id(0) * VW;
  const realv lanes = TO_REAL(LANES);
  Segment s = segment_make(l + R(1e-3) * ((realv)(q & 63) + lanes), (realv)a, (realv)k);
  segment_prepare_rest(&s);
  realv acc = (realv)(0.0);
  for (int m = 0; m < per_item; ++m) {
    const realv v0 = dv * (realv)(m & 255) + R(1e-3) * lanes;
    realv v1;
    const realv t = segment_time_dp(&s, v0, &v1);
    acc += t + v1;
  }
  STOREV(acc, out + q);
}
