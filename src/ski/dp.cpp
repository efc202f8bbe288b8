// Serial dynamic programming over the mesh: R. Debski, AMCS 24(3), 2014, Algorithms 1-4, with the
// relaxation order, tie-breaks, dominance and exact mode fixed in dp.hpp (src/ski/README.md
// §Dynamic programming).
//
// Layout: the values of an edge row are stored end-node major (edge i -> j of row e at
// j * n(e) + i), so the predecessors (k -> i) of every edge leaving node i are contiguous in k and
// the predecessor loop streams through T, carry * V and the predecessor's unit vector. Per-edge
// constants (length, direction, acceleration, exp(-2kl), ...) are computed once per edge and
// hoisted out of the predecessor loop. Only two rows of values are alive; back-pointers are kept
// for every row (uint16: the mesh has at most 4096 columns).
#include "ski/dp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <tuple>

#include "core/errors.hpp"
#include "ski/closed_form.hpp"
#include "ski/segment_model.hpp"
#include "ski/skier_physics.hpp"
#include "ski/solve_option.hpp"
#include "ski/surface.hpp"
#include "ski/trace_back.hpp"

namespace optiline::ski {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint16_t kNoPred = 0xFFFF;

SkierPhysics make_physics(const DpOptions& o) { return SkierPhysics::make(o.slope_deg, o.skier); }

/** Unit direction and length of every edge of edge row e, end-node major (j * n(e) + i). On a
 *  terrain course also the direction's z, the acceleration and the ground at both rows' nodes. */
struct EdgeRow {
  int n_from = 0, n_to = 0;
  std::vector<double> ux, uy, l;
  std::vector<double> uz, acc;         // terrain only
  std::vector<SurfacePoint> from, to;  // terrain only: the ground at the nodes of rows e, e + 1
  // Terrain only: the edges timed on sub-chords (surface_path), and for each edge its index in
  // `split` or -1 (timed on its chord: l, acc).
  std::vector<SurfacePath> split;
  std::vector<std::int32_t> split_at;
  /** Edge idx as it is timed (surface_path's result). */
  SurfacePath path(std::size_t idx) const {
    if (split_at[idx] >= 0) return split[static_cast<std::size_t>(split_at[idx])];
    SurfacePath p;
    p.l_m[0] = l[idx];
    p.a_mps2[0] = acc[idx];
    return p;
  }
};

/** Arrival time and exit speed over a terrain segment entered at speed v0 at time t0_s: the
 *  chord, or each sub-chord in turn, its time added to the running time (the order every
 *  backend uses: t0 + t1 + t2 + ...); infeasible as soon as one part is. Closed form, or the
 *  numeric model at the DP's tolerance. */
[[gnu::always_inline]] inline SegmentResult surface_arrival(const SurfacePath& path, double t0_s,
                                                            double v0, double k_per_m,
                                                            const DpOptions& o) noexcept {
  SegmentResult r;
  r.t_s = t0_s;
  r.v1_mps = v0;
  for (int p = 0; p < path.parts; ++p) {
    const auto pu = static_cast<std::size_t>(p);
    const double l = path.l_m[pu], a = path.a_mps2[pu];
    const SegmentResult q = o.model == SegmentModelKind::kClosed
                                ? closed_evaluate(ClosedSegment::make(l, a, k_per_m), r.v1_mps)
                                : simulate_numeric(l, a, k_per_m, r.v1_mps, o.numeric_rel_tol);
    if (!q.feasible) return SegmentResult{kInf, 0, false};
    r.t_s += q.t_s;
    r.v1_mps = q.v1_mps;
  }
  r.feasible = true;
  return r;
}

/** The turn rules of a terrain course (surface.hpp) from the DP's options and its rules. */
SurfaceTurnRules surface_rules(const DpOptions& o, const RadiusRule& radius,
                               const CarveRule& carve) {
  return {o.turn.kind, o.no_elimination, o.penalty, radius, carve, o.skier.g_mps2};
}
SurfaceTurnRules surface_rules(const DpOptions& o) {
  return surface_rules(o, RadiusRule::make(o.turn, o.skier.g_mps2),
                       CarveRule::make(o.turn, o.skier.mu, o.skier.g_mps2, o.slope_deg));
}

/** Edge row e of a terrain course: every edge the 3-D chord over the ground (surface_segment). */
EdgeRow make_surface_edge_row(const Mesh& mesh, int e, const DpOptions& o) {
  const MeshRow& a = mesh.rows[static_cast<std::size_t>(e)];
  const MeshRow& b = mesh.rows[static_cast<std::size_t>(e + 1)];
  EdgeRow er;
  er.n_from = static_cast<int>(a.x_m.size());
  er.n_to = static_cast<int>(b.x_m.size());
  for (double x : a.x_m) er.from.push_back(o.surface->at(x, a.y_m));
  for (double x : b.x_m) er.to.push_back(o.surface->at(x, b.y_m));
  const std::size_t n = static_cast<std::size_t>(er.n_from) * static_cast<std::size_t>(er.n_to);
  for (auto* v : {&er.ux, &er.uy, &er.uz, &er.l, &er.acc}) v->resize(n);
  er.split_at.assign(n, -1);
  for (int j = 0; j < er.n_to; ++j) {
    for (int i = 0; i < er.n_from; ++i) {
      const std::size_t idx = static_cast<std::size_t>(j) * er.n_from + i;
      const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(j);
      const SurfaceSegment g = surface_segment(er.from[iu], er.to[ju], a.x_m[iu], a.y_m, b.x_m[ju],
                                               b.y_m, o.skier.g_mps2, o.skier.mu);
      if (surface_bends(*o.surface, er.from[iu].z_m, er.to[ju].z_m, a.x_m[iu], a.y_m, b.x_m[ju],
                        b.y_m)) {
        er.split_at[idx] = static_cast<std::int32_t>(er.split.size());
        er.split.push_back(surface_path(*o.surface, er.from[iu], er.to[ju], a.x_m[iu], a.y_m,
                                        b.x_m[ju], b.y_m, o.skier.g_mps2, o.skier.mu));
      }
      er.ux[idx] = g.ux;
      er.uy[idx] = g.uy;
      er.uz[idx] = g.uz;
      er.l[idx] = g.l_m;
      er.acc[idx] = g.a_mps2;
    }
  }
  return er;
}

/** The 3-D turn at node i of edge (i, j) of a terrain course from predecessor k (row e - 1). */
[[gnu::always_inline]] inline SurfaceTurn surface_turn_at(const EdgeRow& prev, const EdgeRow& geom,
                                                          int i, int j, int k, double dax,
                                                          double day) noexcept {
  const std::size_t idx = static_cast<std::size_t>(j) * geom.n_from + i;
  const std::size_t p = static_cast<std::size_t>(i) * prev.n_from + k;
  const double daz =
      geom.to[static_cast<std::size_t>(j)].z_m - prev.from[static_cast<std::size_t>(k)].z_m;
  return surface_turn(prev.ux[p], prev.uy[p], prev.uz[p], geom.ux[idx], geom.uy[idx], geom.uz[idx],
                      geom.from[static_cast<std::size_t>(i)], dax, day, daz);
}

/** Per-predecessor turn inputs of one terrain edge (surface_entries' scratch). */
struct TurnScratch {
  std::vector<double> s, c, chord2;
};

/** The speed entering edge (i, j) of a terrain course from each predecessor k (row e - 1), the
 *  course's turn rule on the 3-D turn at node i, into v0[k] (carry * V_k arriving): the turn
 *  inputs first, then the rule in a loop of plain operations (it vectorises like the plane's). */
[[gnu::always_inline]] inline void surface_entries(const EdgeRow& prev, const EdgeRow& geom, int i,
                                                   int j, const SurfaceTurnRules& rules,
                                                   const double* __restrict cv,
                                                   double* __restrict v0, TurnScratch& ts,
                                                   const double* xa, double xc, double day) {
  const int np = prev.n_from;
  ts.s.resize(static_cast<std::size_t>(np));
  ts.c.resize(static_cast<std::size_t>(np));
  ts.chord2.resize(static_cast<std::size_t>(np));
  double* __restrict s = ts.s.data();
  double* __restrict c = ts.c.data();
  double* __restrict ch = ts.chord2.data();
  for (int k = 0; k < np; ++k) {
    const SurfaceTurn t = surface_turn_at(prev, geom, i, j, k, xc - xa[k], day);
    s[k] = t.s;
    c[k] = t.c;
    ch[k] = t.chord2;
  }
  if (rules.no_elimination) {
    for (int k = 0; k < np; ++k) v0[k] = cv[k];
  } else if (rules.kind == TurnModelKind::kCarve) {
    CarveRule r = rules.carve;  // the DP's: smoothing 0
    r.g_cos = rules.g_mps2 * geom.from[static_cast<std::size_t>(i)].nz;
    for (int k = 0; k < np; ++k) v0[k] = r.entry_speed(cv[k], s[k], c[k], ch[k]);
  } else if (rules.kind == TurnModelKind::kRadius) {
    for (int k = 0; k < np; ++k) v0[k] = rules.radius.entry_speed(cv[k], s[k], ch[k]);
  } else {
    for (int k = 0; k < np; ++k) v0[k] = cv[k] * turn_factor(rules.penalty, false, c[k]);
  }
}

EdgeRow make_edge_row(const Mesh& mesh, int e, const DpOptions& o) {
  if (o.surface) return make_surface_edge_row(mesh, e, o);
  const MeshRow& a = mesh.rows[static_cast<std::size_t>(e)];
  const MeshRow& b = mesh.rows[static_cast<std::size_t>(e + 1)];
  EdgeRow er;
  er.n_from = static_cast<int>(a.x_m.size());
  er.n_to = static_cast<int>(b.x_m.size());
  const std::size_t n = static_cast<std::size_t>(er.n_from) * static_cast<std::size_t>(er.n_to);
  er.ux.resize(n);
  er.uy.resize(n);
  er.l.resize(n);
  const double dy = b.y_m - a.y_m;
  for (int j = 0; j < er.n_to; ++j) {
    for (int i = 0; i < er.n_from; ++i) {
      const std::size_t idx = static_cast<std::size_t>(j) * er.n_from + i;
      const double dx = b.x_m[static_cast<std::size_t>(j)] - a.x_m[static_cast<std::size_t>(i)];
      const double l = std::sqrt(dx * dx + dy * dy);
      er.ux[idx] = dx / l;
      er.uy[idx] = dy / l;
      er.l[idx] = l;
    }
  }
  return er;
}

/** Turn factor with the power as a template constant where it is a small integer, so the
 *  predecessor loop needs no pow() call. kP = 0: no elimination (f = 1); kP = -1: any power. */
template <int kP>
inline double factor(double c, const TurnPenalty& p) noexcept {
  if constexpr (kP == 0) {
    return 1.0;
  } else {
    if (c >= p.upper) return 1.0;
    if (!(c > p.lower)) return 0.0;
    if constexpr (kP < 0) {
      return std::pow(c, p.power);
    } else {
      double r = c;
      for (int b = 1; b < kP; ++b) r *= c;
      return r;
    }
  }
}

/** Per-edge work shared by the kernels. */
struct Best {
  double t = kInf, v = 0;
  std::uint16_t k = kNoPred;
  std::int64_t sims = 0;
};

/** Turn factor as selects of values computed unconditionally (if-convertible, so the loops
 *  below vectorise); the same value as factor<kP> for kP >= 0. */
template <int kP>
[[gnu::always_inline]] inline double factor_select(double c, double upper, double lower,
                                                   const TurnPenalty& pen) noexcept {
  if constexpr (kP == 0) {
    return 1.0;
  } else if constexpr (kP < 0) {
    return factor<-1>(c, pen);
  } else {
    double r = c;
    for (int b = 1; b < kP; ++b) r *= c;
    return c >= upper ? 1.0 : (c > lower ? r : 0.0);
  }
}

/** The template power that selects the radius rule (turn_model.hpp) instead of eq. 29. */
constexpr int kRadiusP = -2;
/** The template power that selects the carve rule (turn_model.hpp). */
constexpr int kCarveP = -3;
/** Whether the turn rule of template power kP needs the predecessor's start node. */
constexpr bool needs_geometry(int p) { return p == kRadiusP || p == kCarveP; }

/** What the radius rule needs of an edge (r, i, j) beyond its predecessors' values: the x of
 *  every predecessor's start node k (row r-1), the x of node j and (y(r+1) - y(r-1))^2. */
struct RadiusRow {
  const double* xa = nullptr;
  double xc = 0, day2 = 0;
  RadiusRule rule;
  CarveRule carve;
};

/** Speed v0 entering edge (i, j) from predecessor k: eq. 29 as (carry * V) * f, or the radius
 *  rule; the same value in every loop below. `xak` is read only by the radius rule. */
template <int kP>
[[gnu::always_inline]] inline double entry_v0(double cvk, double upxk, double upyk, double xak,
                                              double ux, double uy, const RadiusRow& rr,
                                              double upper, double lower,
                                              const TurnPenalty& pen) noexcept {
  if constexpr (kP == kRadiusP) {
    const double dax = rr.xc - xak;
    return rr.rule.entry_speed(cvk, upxk * uy - upyk * ux, dax * dax + rr.day2);
  } else if constexpr (kP == kCarveP) {
    const double dax = rr.xc - xak;
    return rr.carve.entry_speed(cvk, upxk * uy - upyk * ux, upxk * ux + upyk * uy,
                                dax * dax + rr.day2);  // never the surrogate (smoothing 0)
  } else {
    return cvk * factor_select<kP>(upxk * ux + upyk * uy, upper, lower, pen);
  }
}

/** Scratch space of the predecessor loop: candidate time and exit speed per predecessor. */
struct Scratch {
  std::vector<double> cand, v1, z;
  void resize(std::size_t n) {
    cand.resize(n);
    v1.resize(n);
    z.resize(n);
  }
};

/** Strict-less argmin over the candidates: ties go to the lowest k. */
inline Best pick(int np, const Scratch& sc) noexcept {
  Best b;
  const double* cand = sc.cand.data();
  for (int k = 0; k < np; ++k) {
    if (cand[k] < b.t) {
      b.t = cand[k];
      b.k = static_cast<std::uint16_t>(k);
    }
  }
  if (b.k != kNoPred) b.v = sc.v1[b.k];
  return b;
}

/** Closed-form predecessor loop for one edge (the hot loop: Theta(R C^3) evaluations). The two
 *  common cases (k > 0 with a > 0, and k = 0) run as branch-free loops the compiler vectorises,
 *  performing exactly the operations of closed_evaluate() so the result is bit-identical; lanes
 *  whose atanh argument z reaches 1/2 are redone by closed_evaluate(). Other cases (a <= 0 with
 *  drag) go through closed_evaluate() directly. */
template <int kP>
[[gnu::always_inline]] inline Best relax_closed(int np, const double* __restrict tp,
                                                const double* __restrict cv,
                                                const double* __restrict upx,
                                                const double* __restrict upy, double ux, double uy,
                                                const ClosedSegment& cs, const TurnPenalty& pen,
                                                const RadiusRow& rr, Scratch& sc) noexcept {
  double* __restrict cand = sc.cand.data();
  double* __restrict v1s = sc.v1.data();
  double* __restrict zs = sc.z.data();
  const double upper = pen.upper, lower = pen.lower;
  const double e = cs.e, a_l2 = cs.a_l2, l2 = cs.l2;
  if (cs.k_per_m > 0 && cs.a_mps2 > 0) {
    const double vt = cs.vt_mps, kvt = cs.k_per_m * cs.vt_mps;
    for (int k = 0; k < np; ++k) {
      const double v0 = entry_v0<kP>(cv[k], upx[k], upy[k], needs_geometry(kP) ? rr.xa[k] : 0.0, ux,
                                     uy, rr, upper, lower, pen);
      const double w1 = v0 * v0 * e + a_l2;
      const bool ok = (w1 > 0) & (tp[k] < kInf);
      const double v1 = std::sqrt(ok ? w1 : 1.0);
      const double s = v0 + v1;
      const double base = drag_base(e, l2, vt, v0, v1, s);
      const double z = kvt * base;
      const double t = base * atanh_over(z < 0.5 ? z : 0.0);
      cand[k] = ok ? tp[k] + t : kInf;
      v1s[k] = v1;
      zs[k] = ok ? z : 0.0;
    }
    for (int k = 0; k < np; ++k) {
      if (zs[k] >= 0.5) {
        const double v0 = entry_v0<kP>(cv[k], upx[k], upy[k], needs_geometry(kP) ? rr.xa[k] : 0.0,
                                       ux, uy, rr, upper, lower, pen);
        const SegmentResult r = closed_evaluate(cs, v0);
        cand[k] = tp[k] + r.t_s;
      }
    }
    return pick(np, sc);
  }
  if (cs.k_per_m <= 0) {
    const bool a_pos = cs.a_mps2 > 0;
    for (int k = 0; k < np; ++k) {
      const double v0 = entry_v0<kP>(cv[k], upx[k], upy[k], needs_geometry(kP) ? rr.xa[k] : 0.0, ux,
                                     uy, rr, upper, lower, pen);
      const double w1 = v0 * v0 * e + a_l2;
      const bool ok = (w1 > 0) & ((v0 > 0) | a_pos) & (tp[k] < kInf);
      const double v1 = std::sqrt(ok ? w1 : 1.0);
      const double t = l2 / (v0 + v1);
      cand[k] = ok ? tp[k] + t : kInf;
      v1s[k] = v1;
    }
    return pick(np, sc);
  }
  for (int k = 0; k < np; ++k) {
    cand[k] = kInf;
    if (!(tp[k] < kInf)) continue;
    const double v0 = entry_v0<kP>(cv[k], upx[k], upy[k], needs_geometry(kP) ? rr.xa[k] : 0.0, ux,
                                   uy, rr, upper, lower, pen);
    const SegmentResult r = closed_evaluate(cs, v0);
    if (!r.feasible) continue;
    cand[k] = tp[k] + r.t_s;
    v1s[k] = r.v1_mps;
  }
  return pick(np, sc);
}

/** Black-box predecessor loop (numeric model). Every predecessor with turn factor 0 enters at
 *  rest, so its segment is simulated once per edge (eq. 30 where it is exact). */
template <int kP>
Best relax_model(int np, const double* tp, const double* cv, const double* upx, const double* upy,
                 double ux, double uy, double l, double a, double k_per_m, const SegmentModel& m,
                 const TurnPenalty& pen, const RadiusRow& rr) {
  Best b;
  SegmentResult rest;
  bool have_rest = false;
  for (int k = 0; k < np; ++k) {
    const double t_pred = tp[k];
    if (!(t_pred < kInf)) continue;
    const double v0 = entry_v0<kP>(cv[k], upx[k], upy[k], needs_geometry(kP) ? rr.xa[k] : 0.0, ux,
                                   uy, rr, pen.upper, pen.lower, pen);
    SegmentResult r;
    if (v0 == 0) {
      if (!have_rest) {
        rest = m.simulate(l, a, k_per_m, 0.0);
        have_rest = true;
        ++b.sims;
      }
      r = rest;
    } else {
      r = m.simulate(l, a, k_per_m, v0);
      ++b.sims;
    }
    if (!r.feasible) continue;
    const double cand = t_pred + r.t_s;
    if (cand < b.t) {
      b.t = cand;
      b.v = r.v1_mps;
      b.k = static_cast<std::uint16_t>(k);
    }
  }
  return b;
}

/** Predecessor loop of a terrain edge timed on sub-chords (SurfacePath::parts > 1), entry speeds
 *  v0[k] after the turn: closed form, the vectorised loop once per part, each part's arrival
 *  times and exit speeds the next part's entries (so a candidate is T_k + t1 + t2 + ..., as in
 *  surface_arrival); the numeric model predecessor by predecessor. */
[[gnu::always_inline]] inline Best relax_surface_path(
    int np, const double* tp, const double* v0, const double* upx, const double* upy, double ux,
    double uy, const SurfacePath& path, double k_per_m, const DpOptions& o, const RadiusRow& rr,
    Scratch& sc, std::vector<double>& t_acc, std::vector<double>& v_acc) {
  Best b;
  if (o.model != SegmentModelKind::kClosed) {
    for (int k = 0; k < np; ++k) {
      if (!(tp[k] < kInf)) continue;
      const SegmentResult r = surface_arrival(path, tp[k], v0[k], k_per_m, o);
      ++b.sims;
      if (r.feasible && r.t_s < b.t) {
        b.t = r.t_s;
        b.v = r.v1_mps;
        b.k = static_cast<std::uint16_t>(k);
      }
    }
    return b;
  }
  t_acc.assign(tp, tp + np);
  v_acc.assign(v0, v0 + np);
  for (int p = 0; p < path.parts; ++p) {
    const auto pu = static_cast<std::size_t>(p);
    const ClosedSegment cs = ClosedSegment::make(path.l_m[pu], path.a_mps2[pu], k_per_m);
    b = relax_closed<0>(np, t_acc.data(), v_acc.data(), upx, upy, ux, uy, cs, o.penalty, rr, sc);
    std::copy(sc.cand.begin(), sc.cand.begin() + np, t_acc.begin());
    std::copy(sc.v1.begin(), sc.v1.begin() + np, v_acc.begin());
  }
  return b;
}

// GCC clones the DP for AVX2 with run-time dispatch; clang 14 (the sanitizer and fuzz build)
// cannot clone templates, and that build is for checking, not speed.
#if defined(__clang__)
#define OPTILINE_DP_CLONES
#else
#define OPTILINE_DP_CLONES __attribute__((target_clones("avx2", "default")))
#endif

/** The min-T-per-edge DP (the paper's), templated on the turn-factor power. */
/* Kept as one piece: the edge-row loop is the DP's hot path and is compiled inside the AVX2
 *  target_clones function; a helper it called would be compiled for the default target unless
 *  inlined, and the rows share eight buffers that a split would pass around. */
template <int kP>
OPTILINE_DP_CLONES DpSolution solve_heuristic(const Mesh& mesh, const DpOptions& opt) {
  const SkierPhysics ph = make_physics(opt);
  const int rows = mesh.row_count();
  const int edge_rows = rows - 1;
  std::unique_ptr<SegmentModel> model;
  if (opt.model == SegmentModelKind::kNumeric)
    model = make_segment_model(SegmentModelKind::kNumeric);
  const bool closed = !model;
  const double numeric_tol = opt.numeric_rel_tol;

  std::vector<std::vector<std::uint16_t>> back(static_cast<std::size_t>(edge_rows));
  std::vector<double> t_prev, v_prev, t_cur, v_cur;
  EdgeRow prev_geom, geom;
  std::vector<double> cv;
  Scratch scratch;
  RadiusRow rr;
  rr.rule = RadiusRule::make(opt.turn, opt.skier.g_mps2);
  rr.carve = CarveRule::make(opt.turn, opt.skier.mu, opt.skier.g_mps2, opt.slope_deg);
  rr.carve.smoothing = 0;  // the DP solves the model itself
  DpSolution sol;
  const bool surf = opt.surface != nullptr;
  const SurfaceTurnRules rules = surface_rules(opt, rr.rule, rr.carve);
  std::vector<double> v0s, t_acc, v_acc;
  TurnScratch turn_scratch;
  auto simulate_one = [&](double l, double a, double v0) {
    return closed ? closed_evaluate(ClosedSegment::make(l, a, ph.k_per_m), v0)
                  : simulate_numeric(l, a, ph.k_per_m, v0, numeric_tol);
  };

  for (int e = 0; e < edge_rows; ++e) {
    geom = make_edge_row(mesh, e, opt);
    const int nf = geom.n_from, nt = geom.n_to;
    const std::size_t n = static_cast<std::size_t>(nf) * static_cast<std::size_t>(nt);
    t_cur.assign(n, kInf);
    v_cur.assign(n, 0.0);
    auto& bp = back[static_cast<std::size_t>(e)];
    bp.assign(n, kNoPred);
    if (e == 0) {
      for (std::size_t idx = 0; idx < n; ++idx) {
        const SegmentResult r = surf
                                    ? surface_arrival(geom.path(idx), 0.0, 0.0, ph.k_per_m, opt)
                                    : simulate_one(geom.l[idx], ph.acceleration(geom.uy[idx]), 0.0);
        ++sol.simulations;
        if (r.feasible) {
          t_cur[idx] = r.t_s;
          v_cur[idx] = r.v1_mps;
        }
      }
    } else {
      const int np = prev_geom.n_from;
      const auto eu = static_cast<std::size_t>(e);
      const double day = mesh.rows[eu + 1].y_m - mesh.rows[eu - 1].y_m;
      rr.xa = mesh.rows[eu - 1].x_m.data();
      rr.day2 = day * day;
      cv.resize(static_cast<std::size_t>(np));
      v0s.resize(static_cast<std::size_t>(np));
      scratch.resize(static_cast<std::size_t>(np));
      for (int i = 0; i < nf; ++i) {
        const std::size_t pbase = static_cast<std::size_t>(i) * np;
        const double* tp = t_prev.data() + pbase;
        const double* upx = prev_geom.ux.data() + pbase;
        const double* upy = prev_geom.uy.data() + pbase;
        for (int k = 0; k < np; ++k) cv[static_cast<std::size_t>(k)] = ph.carry * v_prev[pbase + k];
        std::int64_t finite_preds = 0;
        for (int k = 0; k < np; ++k) finite_preds += tp[k] < kInf;
        if (finite_preds == 0) continue;  // node i is unreachable: its edges stay at +inf
        for (int j = 0; j < nt; ++j) {
          const std::size_t idx = static_cast<std::size_t>(j) * nf + i;
          const double ux = geom.ux[idx], uy = geom.uy[idx], l = geom.l[idx];
          const double a = surf ? geom.acc[idx] : ph.acceleration(uy);
          rr.xc = mesh.rows[eu + 1].x_m[static_cast<std::size_t>(j)];
          Best b;
          if (surf) {  // terrain: the 3-D turn first, then the segment as under no elimination
            surface_entries(prev_geom, geom, i, j, rules, cv.data(), v0s.data(), turn_scratch,
                            rr.xa, rr.xc, day);
            if (geom.split_at[idx] >= 0) {
              b = relax_surface_path(np, tp, v0s.data(), upx, upy, ux, uy,
                                     geom.split[static_cast<std::size_t>(geom.split_at[idx])],
                                     ph.k_per_m, opt, rr, scratch, t_acc, v_acc);
              if (closed) b.sims = finite_preds;
            } else if (closed) {
              b = relax_closed<0>(np, tp, v0s.data(), upx, upy, ux, uy,
                                  ClosedSegment::make(l, a, ph.k_per_m), opt.penalty, rr, scratch);
              b.sims = finite_preds;
            } else {
              b = relax_model<0>(np, tp, v0s.data(), upx, upy, ux, uy, l, a, ph.k_per_m, *model,
                                 opt.penalty, rr);
            }
          } else if (closed) {
            const ClosedSegment cs = ClosedSegment::make(l, a, ph.k_per_m);
            b = relax_closed<kP>(np, tp, cv.data(), upx, upy, ux, uy, cs, opt.penalty, rr, scratch);
            b.sims = finite_preds;
          } else {
            b = relax_model<kP>(np, tp, cv.data(), upx, upy, ux, uy, l, a, ph.k_per_m, *model,
                                opt.penalty, rr);
          }
          sol.simulations += b.sims;
          t_cur[idx] = b.t;
          v_cur[idx] = b.v;
          bp[idx] = b.k;
        }
      }
    }
    std::swap(t_prev, t_cur);
    std::swap(v_prev, v_cur);
    std::swap(prev_geom, geom);
    if (opt.progress) opt.progress(e + 1, edge_rows);
  }

  const BestLastEdge last = best_last_edge(prev_geom.n_from, prev_geom.n_to, [&](int i, int j) {
    return t_prev[static_cast<std::size_t>(j) * prev_geom.n_from + i];
  });
  if (last.i < 0) return sol;
  const std::vector<int> nodes = trace_back(rows, last, [&](RowId e, ColumnId from, ColumnId to) {
    return ColumnId(back[e.at()][to.at() * mesh.size(e.value()) + from.at()]);
  });
  const std::int64_t sims = sol.simulations;
  sol = simulate_line(mesh, opt, nodes);
  sol.simulations = sims;
  // The DP's own value (the tests check that re-simulating the line reproduces it).
  if (sol.feasible) sol.time_s = last.t_s;
  return sol;
}

/** One Pareto label: arrival time and exit speed of a path ending with an edge. */
struct Label {
  double t = 0, v = 0;
  std::uint16_t pred_k = kNoPred;  ///< predecessor edge's start node
  std::uint32_t pred_label = 0;    ///< index in the predecessor edge's label list
};

/** Keeps the labels no other label dominates (T' <= T and V' >= V); deterministic order:
 *  T ascending, then V descending, then generation order. */
void pareto_filter(std::vector<Label>& labels) {
  std::stable_sort(labels.begin(), labels.end(), [](const Label& x, const Label& y) {
    if (x.t != y.t) return x.t < y.t;
    return x.v > y.v;
  });
  std::size_t out = 0;
  double best_v = -1;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].v > best_v) {
      best_v = labels[i].v;
      labels[out++] = labels[i];
    }
  }
  labels.resize(out);
}

/** The exact (Pareto-label) DP, kept as one piece: like solve_heuristic, one loop over edge rows
 * whose label lists, scratch and back-pointers carry from one row to the next; the rules it applies
 *  (dominance, the turn, the segment) are the named functions above. */
DpSolution solve_exact(const Mesh& mesh, const DpOptions& opt) {
  const SkierPhysics ph = make_physics(opt);
  const int rows = mesh.row_count();
  const int edge_rows = rows - 1;
  const bool closed = opt.model == SegmentModelKind::kClosed;
  DpSolution sol;
  const RadiusRule rule = RadiusRule::make(opt.turn, opt.skier.g_mps2);
  const CarveRule carve = CarveRule::make(opt.turn, opt.skier.mu, opt.skier.g_mps2, opt.slope_deg);
  const bool radius = opt.turn.kind == TurnModelKind::kRadius && !opt.no_elimination;
  const bool carving = opt.turn.kind == TurnModelKind::kCarve && !opt.no_elimination;
  const SurfaceTurnRules rules = surface_rules(opt);
  // labels[e][edge index j * n_from + i]
  std::vector<std::vector<std::vector<Label>>> labels(static_cast<std::size_t>(edge_rows));
  EdgeRow prev_geom, geom;
  std::vector<Label> buffer;
  for (int e = 0; e < edge_rows; ++e) {
    geom = make_edge_row(mesh, e, opt);
    const int nf = geom.n_from, nt = geom.n_to;
    auto& cur = labels[static_cast<std::size_t>(e)];
    cur.assign(static_cast<std::size_t>(nf) * nt, {});
    for (int i = 0; i < nf; ++i) {
      for (int j = 0; j < nt; ++j) {
        const std::size_t idx = static_cast<std::size_t>(j) * nf + i;
        const double ux = geom.ux[idx], uy = geom.uy[idx], l = geom.l[idx];
        const double a = opt.surface ? geom.acc[idx] : ph.acceleration(uy);
        const ClosedSegment cs = ClosedSegment::make(l, a, ph.k_per_m);
        auto sim = [&](double v0) {
          ++sol.simulations;
          return closed ? closed_evaluate(cs, v0)
                        : simulate_numeric(l, a, ph.k_per_m, v0, opt.numeric_rel_tol);
        };
        buffer.clear();
        if (e == 0 && opt.surface) {
          ++sol.simulations;
          const SegmentResult r = surface_arrival(geom.path(idx), 0.0, 0.0, ph.k_per_m, opt);
          if (r.feasible) buffer.push_back({r.t_s, r.v1_mps, kNoPred, 0});
        } else if (e == 0) {
          const SegmentResult r = sim(0.0);
          if (r.feasible) buffer.push_back({r.t_s, r.v1_mps, kNoPred, 0});
        } else {
          const int np = prev_geom.n_from;
          const auto& prev = labels[static_cast<std::size_t>(e - 1)];
          for (int k = 0; k < np; ++k) {
            const std::size_t pidx = static_cast<std::size_t>(i) * np + k;
            const auto& pl = prev[pidx];
            if (pl.empty()) continue;
            if (opt.surface) {  // terrain: per label, the 3-D turn (surface_entries)
              const SurfacePath path = geom.path(idx);
              for (std::size_t q = 0; q < pl.size(); ++q) {
                const double cvq = ph.carry * pl[q].v;
                const MeshRow& ra = mesh.rows[static_cast<std::size_t>(e - 1)];
                const MeshRow& rc = mesh.rows[static_cast<std::size_t>(e + 1)];
                const SurfaceTurn st = surface_turn_at(
                    prev_geom, geom, i, j, k,
                    rc.x_m[static_cast<std::size_t>(j)] - ra.x_m[static_cast<std::size_t>(k)],
                    rc.y_m - ra.y_m);
                const double v0 =
                    rules.entry_speed(cvq, st, geom.from[static_cast<std::size_t>(i)].nz);
                ++sol.simulations;
                const SegmentResult r = surface_arrival(path, pl[q].t, v0, ph.k_per_m, opt);
                if (r.feasible) {
                  buffer.push_back({r.t_s, r.v1_mps, static_cast<std::uint16_t>(k),
                                    static_cast<std::uint32_t>(q)});
                }
              }
              continue;
            }
            // v0 = min((carry * V) * f, cap): eq. 29 has cap = +inf, the radius rule f = 1.
            double f = 1, cap = kInf;
            if (carving) {
              // Per label: the carve rule's loss depends on the entry speed.
              const MeshRow& ra = mesh.rows[static_cast<std::size_t>(e - 1)];
              const MeshRow& rc = mesh.rows[static_cast<std::size_t>(e + 1)];
              for (std::size_t q = 0; q < pl.size(); ++q) {
                const double v0 =
                    carve.entry_speed(ph.carry * pl[q].v, prev_geom.ux[pidx], prev_geom.uy[pidx],
                                      ux, uy, ra.x_m[static_cast<std::size_t>(k)], ra.y_m,
                                      rc.x_m[static_cast<std::size_t>(j)], rc.y_m);
                const SegmentResult r = sim(v0);
                if (r.feasible) {
                  buffer.push_back({pl[q].t + r.t_s, r.v1_mps, static_cast<std::uint16_t>(k),
                                    static_cast<std::uint32_t>(q)});
                }
              }
              continue;
            }
            if (radius) {
              const MeshRow& ra = mesh.rows[static_cast<std::size_t>(e - 1)];
              cap = rule.entry_speed(
                  kInf, prev_geom.ux[pidx], prev_geom.uy[pidx], ux, uy,
                  ra.x_m[static_cast<std::size_t>(k)], ra.y_m,
                  mesh.rows[static_cast<std::size_t>(e + 1)].x_m[static_cast<std::size_t>(j)],
                  mesh.rows[static_cast<std::size_t>(e + 1)].y_m);
            } else {
              const double c = prev_geom.ux[pidx] * ux + prev_geom.uy[pidx] * uy;
              f = turn_factor(opt.penalty, opt.no_elimination, c);
            }
            if (f == 0 || cap == 0) {
              // All of this edge's labels enter at rest: only the fastest can matter.
              const SegmentResult r = sim(0.0);
              if (r.feasible)
                buffer.push_back({pl[0].t + r.t_s, r.v1_mps, static_cast<std::uint16_t>(k), 0});
              continue;
            }
            for (std::size_t q = 0; q < pl.size(); ++q) {
              const double cv = ph.carry * pl[q].v * f;
              const SegmentResult r = sim(cv < cap ? cv : cap);
              if (r.feasible) {
                buffer.push_back({pl[q].t + r.t_s, r.v1_mps, static_cast<std::uint16_t>(k),
                                  static_cast<std::uint32_t>(q)});
              }
            }
          }
        }
        pareto_filter(buffer);
        sol.labels += static_cast<std::int64_t>(buffer.size());
        if (sol.labels > opt.max_labels) {
          throw OptionError(SolveOption::kExact,
                            "needs more than " + std::to_string(opt.max_labels) +
                                " Pareto labels (24 bytes each) on this " +
                                std::to_string(mesh.columns) + "-column mesh; use fewer columns");
        }
        sol.max_labels_per_edge = std::max<std::int64_t>(sol.max_labels_per_edge,
                                                         static_cast<std::int64_t>(buffer.size()));
        cur[idx] = buffer;
      }
    }
    std::swap(prev_geom, geom);
    if (opt.progress) opt.progress(e + 1, edge_rows);
  }
  const auto& last_row = labels[static_cast<std::size_t>(edge_rows - 1)];
  const BestLastEdge last = best_last_edge(prev_geom.n_from, prev_geom.n_to, [&](int i, int j) {
    const auto& l = last_row[static_cast<std::size_t>(j) * prev_geom.n_from + i];
    return l.empty() ? kInf : l[0].t;
  });
  if (last.i < 0) return sol;
  std::uint32_t q = 0;  // label index along the traced line (0: the fastest at the finish)
  const std::vector<int> nodes = trace_back(rows, last, [&](RowId e, ColumnId from, ColumnId to) {
    const Label& lab = labels[e.at()][to.at() * mesh.size(e.value()) + from.at()][q];
    q = lab.pred_label;
    return ColumnId(static_cast<int>(lab.pred_k));
  });
  const auto stats = std::make_tuple(sol.simulations, sol.labels, sol.max_labels_per_edge);
  sol = simulate_line(mesh, opt, nodes);
  std::tie(sol.simulations, sol.labels, sol.max_labels_per_edge) = stats;
  if (sol.feasible) sol.time_s = last.t_s;
  return sol;
}

}  // namespace

double turn_factor(const TurnPenalty& penalty, bool no_elimination, double cos_delta) noexcept {
  if (no_elimination) return 1.0;
  // Small integer powers by repeated multiplication, exactly as the DP's specialised loops.
  using Factor = double (*)(double, const TurnPenalty&) noexcept;
  static constexpr Factor kByPower[] = {nullptr,   factor<1>, factor<2>, factor<3>, factor<4>,
                                        factor<5>, factor<6>, factor<7>, factor<8>};
  if (const int p = integer_power(penalty); p > 0) return kByPower[p](cos_delta, penalty);
  return factor<-1>(cos_delta, penalty);
}

DpSolution simulate_line(const Mesh& mesh, const DpOptions& opt, const std::vector<int>& nodes) {
  const int rows = mesh.row_count();
  std::vector<double> x(static_cast<std::size_t>(rows)), y(static_cast<std::size_t>(rows));
  bool valid = static_cast<int>(nodes.size()) == rows;
  for (int r = 0; valid && r < rows; ++r) {
    const MeshRow& row = mesh.rows[static_cast<std::size_t>(r)];
    const int i = nodes[static_cast<std::size_t>(r)];
    valid = i >= 0 && i < static_cast<int>(row.x_m.size());
    if (valid) {
      x[static_cast<std::size_t>(r)] = row.x_m[static_cast<std::size_t>(i)];
      y[static_cast<std::size_t>(r)] = row.y_m;
    }
  }
  DpSolution sol;
  if (valid) sol = simulate_path(x, y, opt);
  if (!valid) {
    sol.t_s.assign(static_cast<std::size_t>(rows), 0.0);
    sol.v_in_mps.assign(static_cast<std::size_t>(rows), 0.0);
    sol.v_out_mps.assign(static_cast<std::size_t>(rows), 0.0);
  }
  sol.nodes = nodes;
  return sol;
}

namespace {

/** path_step on a terrain course: the 3-D segment over the ground and the 3-D turn at its start
 *  (the DP's surface_segment and surface_turn on the same points). */
inline SegmentResult surface_path_step(const SkierPhysics& ph, const SurfaceTurnRules& rules,
                                       const DpOptions& opt, const TurnFactorFn* factor, int e,
                                       double x0, double y0, double x1, double y1, PathState& s,
                                       double& v0_out) {
  const SurfacePoint p0 = opt.surface->at(x0, y0), p1 = opt.surface->at(x1, y1);
  const SurfacePath path =
      surface_path(*opt.surface, p0, p1, x0, y0, x1, y1, opt.skier.g_mps2, opt.skier.mu);
  const SurfaceSegment& g = path.chord;
  double v0 = 0;
  if (e > 0) {
    const SurfaceTurn t = surface_turn(s.ux, s.uy, s.uz, g.ux, g.uy, g.uz, p0, x1 - s.x_from_m,
                                       y1 - s.y_from_m, p1.z_m - s.z_from_m);
    const double cv = ph.carry * s.v_in_mps;
    v0 = factor ? cv * (*factor)(e, t.c) : rules.entry_speed(cv, t, p0.nz);
  }
  v0_out = v0;
  const SegmentResult r = surface_arrival(path, s.t_s, v0, ph.k_per_m, opt);
  if (!r.feasible) return r;
  s = {r.t_s, r.v1_mps, g.ux, g.uy, x0, y0, g.uz, p0.z_m};
  return r;  // t_s: the arrival time (the callers read the state)
}

/** The speed leaving row e > 0 of a plane path, entered in `s`, the next segment's direction
 *  (ux, uy) ending at (x1, y1): the DP's turn operations. */
inline double plane_entry(const PathRules& pr, const DpOptions& opt, const TurnFactorFn* factor,
                          int e, const PathState& s, double ux, double uy, double x1,
                          double y1) noexcept {
  if (!factor && !opt.no_elimination && opt.turn.kind == TurnModelKind::kCarve)
    return pr.carve.entry_speed(pr.physics.carry * s.v_in_mps, s.ux, s.uy, ux, uy, s.x_from_m,
                                s.y_from_m, x1, y1);
  if (!factor && !opt.no_elimination && opt.turn.kind == TurnModelKind::kRadius)
    return pr.radius.entry_speed(pr.physics.carry * s.v_in_mps, s.ux, s.uy, ux, uy, s.x_from_m,
                                 s.y_from_m, x1, y1);
  const double c = s.ux * ux + s.uy * uy;
  const double f = factor ? (*factor)(e, c) : turn_factor(opt.penalty, opt.no_elimination, c);
  return pr.physics.carry * s.v_in_mps * f;
}

/** One segment of a path, from row e to e + 1, entering in state `s` (updated to the state at
 *  row e + 1): the DP's operations, in the same order as its predecessor loop. `v0_out` is the
 *  speed leaving row e after the turn factor. */
inline SegmentResult path_step(const PathRules& pr, const DpOptions& opt,
                               const TurnFactorFn* factor, int e, double x0, double y0, double x1,
                               double y1, PathState& s, double& v0_out) {
  if (opt.surface)
    return surface_path_step(pr.physics, surface_rules(opt, pr.radius, pr.carve), opt, factor, e,
                             x0, y0, x1, y1, s, v0_out);
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double l = std::sqrt(dx * dx + dy * dy);
  const double ux = dx / l, uy = dy / l;
  const double v0 = e > 0 ? plane_entry(pr, opt, factor, e, s, ux, uy, x1, y1) : 0.0;
  v0_out = v0;
  const double acc = pr.physics.acceleration(uy);
  const SegmentResult r =
      opt.model == SegmentModelKind::kClosed
          ? closed_evaluate(ClosedSegment::make(l, acc, pr.physics.k_per_m), v0)
          : simulate_numeric(l, acc, pr.physics.k_per_m, v0, opt.numeric_rel_tol);
  if (r.feasible) s = {s.t_s + r.t_s, r.v1_mps, ux, uy, x0, y0};
  return r;
}

}  // namespace

PathRules PathRules::make(const DpOptions& opt) noexcept {
  return {make_physics(opt), RadiusRule::make(opt.turn, opt.skier.g_mps2),
          CarveRule::make(opt.turn, opt.skier.mu, opt.skier.g_mps2, opt.slope_deg)};
}

PathSegment path_segment(const PathRules& pr, double x0, double y0, double x1, double y1) noexcept {
  PathSegment g;
  g.x0 = x0;
  g.y0 = y0;
  g.x1 = x1;
  g.y1 = y1;
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double l = std::sqrt(dx * dx + dy * dy);
  g.ux = dx / l;
  g.uy = dy / l;
  g.closed = ClosedSegment::make(l, pr.physics.acceleration(g.uy), pr.physics.k_per_m);
  return g;
}

bool path_step_plane(const PathRules& pr, const DpOptions& opt, const TurnFactorFn* factor, int e,
                     const PathSegment& g, PathState& s) noexcept {
  const double v0 = e > 0 ? plane_entry(pr, opt, factor, e, s, g.ux, g.uy, g.x1, g.y1) : 0.0;
  const SegmentResult r = closed_evaluate(g.closed, v0);
  if (!r.feasible) return false;
  s = {s.t_s + r.t_s, r.v1_mps, g.ux, g.uy, g.x0, g.y0};
  return true;
}

double simulate_path_from(const PathRules& pr, const double* x_m, const double* y_m, int rows,
                          int from, PathState state, const DpOptions& opt,
                          const TurnFactorFn* factor, PathState* states,
                          std::int64_t& simulations) {
  double v0 = 0;
  for (int e = from; e + 1 < rows; ++e) {
    const auto eu = static_cast<std::size_t>(e);
    const SegmentResult r =
        path_step(pr, opt, factor, e, x_m[eu], y_m[eu], x_m[eu + 1], y_m[eu + 1], state, v0);
    ++simulations;
    if (!r.feasible) return kInf;
    if (states) states[eu + 1] = state;
  }
  return state.t_s;
}

double simulate_path_from(const double* x_m, const double* y_m, int rows, int from, PathState state,
                          const DpOptions& opt, const TurnFactorFn* factor, PathState* states,
                          std::int64_t& simulations) {
  return simulate_path_from(PathRules::make(opt), x_m, y_m, rows, from, state, opt, factor, states,
                            simulations);
}

DpSolution simulate_path(const std::vector<double>& x_m, const std::vector<double>& y_m,
                         const DpOptions& opt, const TurnFactorFn* factor) {
  const PathRules pr = PathRules::make(opt);
  const int rows = static_cast<int>(x_m.size());
  DpSolution sol;
  sol.t_s.assign(static_cast<std::size_t>(rows), 0.0);
  sol.v_in_mps.assign(static_cast<std::size_t>(rows), 0.0);
  sol.v_out_mps.assign(static_cast<std::size_t>(rows), 0.0);
  if (rows < 2 || y_m.size() != x_m.size()) return sol;
  PathState s;
  for (int e = 0; e + 1 < rows; ++e) {
    const auto eu = static_cast<std::size_t>(e);
    const SegmentResult r = path_step(pr, opt, factor, e, x_m[eu], y_m[eu], x_m[eu + 1],
                                      y_m[eu + 1], s, sol.v_out_mps[eu]);
    ++sol.simulations;
    if (!r.feasible) return sol;
    sol.t_s[eu + 1] = s.t_s;
    sol.v_in_mps[eu + 1] = s.v_in_mps;
  }
  sol.v_out_mps[static_cast<std::size_t>(rows - 1)] =
      sol.v_in_mps[static_cast<std::size_t>(rows - 1)];
  sol.feasible = true;
  sol.time_s = s.t_s;
  return sol;
}

DpOptions course_dp_options(const Course& course) {
  DpOptions o;
  o.slope_deg = course.slope_deg;
  o.surface = course.surface;
  o.skier = course.skier;
  o.penalty = course.penalty;
  o.turn = course.turn;
  o.model = course.model;
  return o;
}

DpSolution solve_dp_serial(const Mesh& mesh, const DpOptions& options) {
  if (options.exact) return solve_exact(mesh, options);
  // Terrain: one instantiation, the turn rules run on the 3-D turn (surface_entries).
  if (options.surface) return solve_heuristic<0>(mesh, options);
  if (options.no_elimination) return solve_heuristic<0>(mesh, options);
  if (options.turn.kind == TurnModelKind::kRadius) return solve_heuristic<kRadiusP>(mesh, options);
  if (options.turn.kind == TurnModelKind::kCarve) return solve_heuristic<kCarveP>(mesh, options);
  switch (integer_power(options.penalty)) {
    case 1:
      return solve_heuristic<1>(mesh, options);
    case 2:
      return solve_heuristic<2>(mesh, options);
    case 3:
      return solve_heuristic<3>(mesh, options);
    case 4:
      return solve_heuristic<4>(mesh, options);
    case 5:
      return solve_heuristic<5>(mesh, options);
    case 6:
      return solve_heuristic<6>(mesh, options);
    case 7:
      return solve_heuristic<7>(mesh, options);
    case 8:
      return solve_heuristic<8>(mesh, options);
    default:
      break;
  }
  return solve_heuristic<-1>(mesh, options);
}

}  // namespace optiline::ski
