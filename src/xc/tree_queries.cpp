// Track queries from the box tree (tree_queries.hpp): depth-first searches over the tree's boxes
// pruned by chord bounds (box_tree.hpp), so furthest and closest fixes cost about log n boxes.
#include "xc/tree_queries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "xc/furthest_hull.hpp"

namespace optiline::xc {
namespace {
constexpr std::int64_t kBruteSize = 8;  // a tree node this small is scanned point by point
constexpr int kStackDepth = 128;        // depth-first stack: one more entry per tree level at most
constexpr std::size_t kCandidateBatch = 32;  // closest<true>: candidate pairs measured together
}  // namespace

TreeQueries::TreeQueries(std::vector<geo::LatLon> track, geo::EarthModel model)
    : g_(std::move(track), model), tree_(g_) {}

std::pair<double, std::int64_t> TreeQueries::furthest_before(std::int64_t t) {
  // Memoised per fix, allocated on first use (most --best-only solves ask a few dozen).
  if (fb_.empty()) fb_.assign(static_cast<std::size_t>(g_.size()), {-1.0, -1});
  if (fb_[t].second < 0) fb_[t] = furthest<true>(t, 0, t, t);
  return fb_[t];
}

std::pair<double, std::int64_t> TreeQueries::furthest_after(std::int64_t t) {
  if (fe_.empty()) fe_.assign(static_cast<std::size_t>(g_.size()), {-1.0, -1});
  if (fe_[t].second < 0) fe_[t] = furthest<true>(t, t, g_.size() - 1, t);
  return fe_[t];
}

ClosingPair TreeQueries::closing(std::int64_t b, std::int64_t a) {
  if (a <= b) return {0.0, a, a};
  const std::uint64_t key = (static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint64_t>(a);
  auto it = closing_exact_.find(key);
  if (it != closing_exact_.end()) return it->second;
  ClosingPair cp = closest<true>(b, a, {g_.distance_km(b, a), b, a});
  closing_exact_.emplace(key, cp);
  if (g_.model() == geo::EarthModel::kFaiSphere) closing_lb_.emplace(key, cp);
  return cp;
}

double TreeQueries::closing_lower(std::int64_t b, std::int64_t a) noexcept {
  if (a <= b) return 0.0;
  const std::uint64_t key = (static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint64_t>(a);
  auto it = closing_lb_.find(key);
  if (it != closing_lb_.end()) return it->second.gap_km;
  // Exact distances on the sphere, where the exact and the chord searches coincide; the chord
  // bound on WGS84. Only the gap is asked for, so the search may start from any feasible pair
  // (warm_closest); the pair a candidate is scored with comes from closing(), unchanged. The
  // first kWarmAfter queries on the sphere go through closing() itself, whose pairs the leaves
  // then find memoised: a search that asks few gaps (most --best-only solves) gains more from
  // that than from warm starts, whose coarse queries cost a search each.
  const bool sphere = g_.model() == geo::EarthModel::kFaiSphere;
  if (sphere && closing_lb_.size() < kWarmAfter) return closing(b, a).gap_km;
  const ClosingPair v =
      sphere ? warm_closest<true>(b, a, kWarmUnit) : warm_closest<false>(b, a, kWarmUnit);
  closing_lb_.emplace(key, v);
  return v.gap_km;
}

double TreeQueries::closing_lower_within(std::int64_t b, std::int64_t a, std::int64_t outer_b,
                                         std::int64_t outer_a) noexcept {
  // The outer query's pairs include this one's (s <= b <= outer_b, e >= a >= outer_a): when its
  // closest pair is one of this query's, no pair here is closer, so the gap is that pair's.
  if (a > b && outer_b >= b && outer_a <= a) {
    const std::uint64_t key = (static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint64_t>(a);
    if (closing_lb_.find(key) == closing_lb_.end()) {
      auto it = closing_lb_.find((static_cast<std::uint64_t>(outer_b) << 32) |
                                 static_cast<std::uint64_t>(outer_a));
      if (it != closing_lb_.end() && it->second.start <= b && it->second.finish >= a) {
        closing_lb_.emplace(key, it->second);
        return it->second.gap_km;
      }
    }
  }
  return closing_lower(b, a);
}

template <bool kExact>
ClosingPair TreeQueries::warm_closest(std::int64_t b, std::int64_t a, std::int64_t unit) {
  // The closest pair of the coarser query, b rounded down and a rounded up to a multiple of
  // `unit`, has s <= b and e >= a, so it is a pair of this query too, usually a close one: the
  // search starts from its gap and prunes far more. The minimum gap is the same whatever pair
  // it starts from (every pruning test only drops pairs that cannot be strictly closer); which
  // of equally close pairs is returned may differ, which is why closing() does not use it.
  const std::int64_t n = g_.size();
  ClosingPair warm{
      kExact ? g_.distance_km(b, a) : g_.lower_from_chord(chord_km(g_.point(b), g_.point(a))), b,
      a};
  const std::int64_t bc = b / unit * unit, ac = (a + unit - 1) / unit * unit;
  if (unit < n && ac < n && bc < ac && (bc != b || ac != a)) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(bc) << 32) | static_cast<std::uint64_t>(ac);
    auto it = coarse_pairs_.find(key);
    if (it == coarse_pairs_.end()) {
      it = coarse_pairs_.emplace(key, warm_closest<kExact>(bc, ac, unit * kWarmUnit)).first;
    }
    if (it->second.gap_km < warm.gap_km) warm = it->second;
  }
  return closest<kExact>(b, a, warm);
}

void TreeQueries::prepare_furthest_bounds(FurthestMethod method) {
  const std::int64_t n = g_.size();
  fb_ub_.assign(n, 0);
  fe_ub_.assign(n, 0);
  std::vector<std::int64_t> fb_arg(n), fe_arg(n);
  // The hull gives the tree search's squared chord and the coordinates of the fix it returns
  // (src/xc/README.md §Algorithm, "Furthest chords from the hull"); where another fix at other
  // coordinates ties, the tree search says which one, as it would have.
  std::vector<char> tied;
  const bool by_hull = method == FurthestMethod::kHull;
  // The hull writes its squared chords into fb_ub_ / fe_ub_ and its fixes into the args; each
  // is read once, just before it is overwritten with the bound.
  bool hull_ok = by_hull && furthest_chords_by_hull(g_, true, fb_ub_, fb_arg, tied);
  std::int64_t warm = 0;
  for (std::int64_t t = 0; t < n; ++t) {
    const auto [c, arg] = hull_ok && !tied[t] ? std::pair{std::sqrt(fb_ub_[t]), fb_arg[t]}
                                              : furthest<false>(t, 0, t, warm);
    fb_ub_[t] = g_.upper_from_chord(c);
    fb_arg[t] = warm = arg;
  }
  hull_ok = by_hull && furthest_chords_by_hull(g_, false, fe_ub_, fe_arg, tied);
  warm = n - 1;
  for (std::int64_t t = n - 1; t >= 0; --t) {
    const auto [c, arg] = hull_ok && !tied[t] ? std::pair{std::sqrt(fe_ub_[t]), fe_arg[t]}
                                              : furthest<false>(t, t, n - 1, warm);
    fe_ub_[t] = g_.upper_from_chord(c);
    fe_arg[t] = warm = arg;
  }
  const std::int64_t slots = tree_.slots();
  node_fb_.assign(slots, 0);
  node_fe_.assign(slots, 0);
  const std::int64_t L = tree_.leaves();
  for (std::int64_t i = 0; i < n; ++i) {
    node_fb_[L + i] = fb_ub_[i];
    node_fe_[L + i] = fe_ub_[i];
  }
  for (std::int64_t k = L - 1; k >= 1; --k) {
    node_fb_[k] = std::max(node_fb_[2 * k], node_fb_[2 * k + 1]);
    node_fe_[k] = std::max(node_fe_[2 * k], node_fe_[2 * k + 1]);
  }
  // Boxes of the furthest starts / finishes of each node's fixes: the first leg of any t1 in
  // node k runs from a point of start_box(k), which couples it with the second leg.
  start_box_.assign(slots, Box3{});
  end_box_.assign(slots, Box3{});
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& a = g_.point(fb_arg[i]);
    const Vec3& b = g_.point(fe_arg[i]);
    start_box_[L + i] = Box3{{a.x, a.y, a.z}, {a.x, a.y, a.z}};
    end_box_[L + i] = Box3{{b.x, b.y, b.z}, {b.x, b.y, b.z}};
  }
  for (std::int64_t k = L - 1; k >= 1; --k) {
    for (std::vector<Box3>* v : {&start_box_, &end_box_}) {
      Box3& o = (*v)[k];
      const Box3& l = (*v)[2 * k];
      const Box3& r = (*v)[2 * k + 1];
      if (tree_.count(2 * k + 1) == 0) {
        o = l;
        continue;
      }
      for (int a = 0; a < 3; ++a) {
        o.lo[a] = std::min(l.lo[a], r.lo[a]);
        o.hi[a] = std::max(l.hi[a], r.hi[a]);
      }
    }
  }
}

namespace {

/** max_chord_km(a, b) squared: the same sum, without the square root. */
inline double max_chord2(const Box3& a, const Box3& b) noexcept {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max(a.hi[k] - b.lo[k], b.hi[k] - a.lo[k]);
    s += d * d;
  }
  return s;
}

/** min_chord_km(a, b) squared: the same sum, without the square root. */
inline double min_chord2(const Box3& a, const Box3& b) noexcept {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]});
    s += d * d;
  }
  return s;
}

/** chord_km(a, b) squared: the same sum, without the square root. */
inline double chord2(const Vec3& a, const Vec3& b) noexcept {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

/** A squared chord above which TrackGeometry::lower_from_chord is surely >= `gap` km, so the
 *  closest-pair scan may skip a pair without its root. On both earth models lower_from_chord(c)
 *  >= c (1 - 1e-11) - 1e-9 (the sphere's arc is at least its chord); the relative 1e-9 on top
 *  is a million times the rounding of these few operations, and pairs between the exact
 *  threshold and this one take the exact test. */
inline double far_chord2(double gap) noexcept {
  const double c = (gap + 1e-9) / (1 - 1e-11) * (1 + 1e-9);
  return c * c * (1 + 1e-9);
}

/** Whether sqrt(a) > sqrt(b) for sums of squares a, b >= 0, mostly without a square root:
 *  sqrt is monotone, so a <= b decides "no"; a > b decides "yes" unless a is within 2^-50 of b
 *  relatively, where both may round to the same root (then the roots are compared). */
inline bool root_greater(double a, double b) noexcept {
  if (a <= b) return false;
  return a - b > a * 0x1p-50 || std::sqrt(a) > std::sqrt(b);
}

}  // namespace

std::pair<double, std::int64_t> TreeQueries::furthest_chord(std::int64_t t, std::int64_t lo,
                                                            std::int64_t hi,
                                                            std::int64_t warm) const {
  // The search of furthest<true>, on chords, step for step: the same boxes visited in the same
  // order, the same pruning and the same strict improvements, so the same fix. Only the
  // arithmetic is cheaper: each box's largest chord is computed once (when its parent orders
  // its children, kept on the stack for its own test) and compared as a sum of squares, its
  // root taken only where two sums are too close for the comparison to decide (root_greater).
  const Vec3& p = g_.point(t);
  const Box3 pb{{p.x, p.y, p.z}, {p.x, p.y, p.z}};
  warm = std::clamp(warm, lo, hi);
  double best2 = chord2(p, g_.point(warm));  // best chord = sqrt(best2)
  std::int64_t arg = warm;
  struct Entry {
    std::int64_t k;
    double c2;  // the box's largest chord, squared (-1: no fix under it)
  };
  Entry stack[kStackDepth];
  int top = 0;
  stack[top++] = {1, max_chord2(pb, tree_.box(1))};
  while (top > 0) {
    const Entry e = stack[--top];
    const std::int64_t k = e.k;
    if (tree_.count(k) == 0 || tree_.last(k) < lo || tree_.first(k) > hi) continue;
    if (!root_greater(e.c2, best2)) continue;  // chord <= best: nothing better inside
    if (tree_.count(k) <= kBruteSize) {
      const std::int64_t a = std::max(lo, tree_.first(k)), b = std::min(hi, tree_.last(k));
      for (std::int64_t i = a; i <= b; ++i) {
        const double ci2 = chord2(p, g_.point(i));
        if (root_greater(ci2, best2)) best2 = ci2, arg = i;
      }
      continue;
    }
    const std::int64_t l = 2 * k, r = 2 * k + 1;
    const double cl2 = tree_.count(l) ? max_chord2(pb, tree_.box(l)) : -1;
    const double cr2 = tree_.count(r) ? max_chord2(pb, tree_.box(r)) : -1;
    // furthest<true>: the weaker child is pushed first, the left one on ties of the chords
    // (cl >= cr with cl = sqrt(cl2), -1 for an empty child).
    const bool left_first = cl2 < 0 || cr2 < 0 ? cl2 >= cr2 : !root_greater(cr2, cl2);
    if (left_first) {
      stack[top++] = {r, cr2};
      stack[top++] = {l, cl2};
    } else {
      stack[top++] = {l, cl2};
      stack[top++] = {r, cr2};
    }
  }
  return {std::sqrt(best2), arg};
}

template <bool kExact>
std::pair<double, std::int64_t> TreeQueries::furthest(std::int64_t t, std::int64_t lo,
                                                      std::int64_t hi, std::int64_t warm) const {
  if constexpr (!kExact) return furthest_chord(t, lo, hi, warm);
  const Vec3& p = g_.point(t);
  const Box3 pb{{p.x, p.y, p.z}, {p.x, p.y, p.z}};
  warm = std::clamp(warm, lo, hi);
  std::pair<double, std::int64_t> best{
      kExact ? g_.distance_km(t, warm) : chord_km(p, g_.point(warm)), warm};
  std::int64_t stack[kStackDepth];
  int top = 0;
  stack[top++] = 1;
  while (top > 0) {
    const std::int64_t k = stack[--top];
    if (tree_.count(k) == 0 || tree_.last(k) < lo || tree_.first(k) > hi) continue;
    const double c = max_chord_km(pb, tree_.box(k));
    if ((kExact ? g_.upper_from_chord(c) : c) <= best.first) continue;
    if (tree_.count(k) <= kBruteSize) {
      const std::int64_t a = std::max(lo, tree_.first(k)), b = std::min(hi, tree_.last(k));
      for (std::int64_t i = a; i <= b; ++i) {
        const double ci = chord_km(p, g_.point(i));
        if (!kExact) {
          if (ci > best.first) best = {ci, i};
        } else if (g_.upper_from_chord(ci) > best.first) {
          const double d = g_.distance_km(t, i);
          if (d > best.first) best = {d, i};
        }
      }
      continue;
    }
    const std::int64_t l = 2 * k, r = 2 * k + 1;
    const double cl = tree_.count(l) ? max_chord_km(pb, tree_.box(l)) : -1;
    const double cr = tree_.count(r) ? max_chord_km(pb, tree_.box(r)) : -1;
    // push the weaker child first so the stronger one is explored first
    if (cl >= cr) {
      stack[top++] = r;
      stack[top++] = l;
    } else {
      stack[top++] = l;
      stack[top++] = r;
    }
  }
  return best;
}

template <bool kExact>
ClosingPair TreeQueries::closest(std::int64_t b, std::int64_t a, ClosingPair best) const {
  // kExact: the search runs on chords and measures exactly only the pairs that may be closest.
  // Every fix pair's exact distance d lies in [lower_from_chord(c), upper_from_chord(c)] of its
  // chord c, so the smallest exact gap G is at most ub, the smallest upper bound met so far (or
  // the start's gap), and a pair with d = G has lower_from_chord(c) <= G <= ub: it is kept as a
  // candidate, and no box holding it is pruned. The candidates are measured in the order the
  // plain search (an exact distance at every pair it does not prune) meets them, each replacing
  // the best only when strictly closer, as there: the same pair, with a few exact distances
  // instead of one per pair (on the sphere most of the search's time went to haversines). They
  // are measured in batches (kCandidateBatch), so a cluster of coincident fixes, whose pairs all
  // fall within the bounds' margins, costs no more than before: after a batch, a pair whose
  // lower bound does not beat the exact best is skipped as in the plain search.
  const std::int64_t n = g_.size();
  using Pair = NodePair;
  std::vector<Pair>& stack = pair_stack_;
  std::vector<Candidate>& cands = candidates_;
  stack.clear();
  cands.clear();
  stack.push_back({1, 1, 0.0});
  double ub = best.gap_km;  // kExact: an upper bound on the closest exact gap; else best.gap_km
  double far2_all = far_chord2(ub);  // far_chord2(min(ub, best.gap_km)), kept up to date
  const auto measure = [&] {
    for (const Candidate& k : cands) {
      if (k.lower_km > ub || k.lower_km >= best.gap_km) continue;
      const double d = g_.distance_km(k.s, k.e);
      if (d < best.gap_km) best = {d, k.s, k.e};
    }
    cands.clear();
    far2_all = far_chord2(std::min(ub, best.gap_km));
  };
  // A pair or box whose chord's lower bound is `lo` cannot hold the pair returned.
  const auto skip = [&](double lo) { return lo > ub || lo >= best.gap_km; };
  while (!stack.empty()) {
    const Pair pr = stack.back();
    stack.pop_back();
    const std::int64_t u = pr.u, v = pr.v;
    if (tree_.first(u) > b || tree_.last(v) < a) continue;
    const double lb2 = pr.lb2;
    if (lb2 > far2_all) continue;  // skip() would say so
    if (skip(g_.lower_from_chord(std::sqrt(lb2)))) continue;
    const bool small_u = tree_.count(u) <= kBruteSize, small_v = tree_.count(v) <= kBruteSize;
    if (small_u && small_v) {
      const std::int64_t s1 = std::min(b, tree_.last(u));
      const std::int64_t e0 = std::max(a, tree_.first(v)), e1 = std::min(n - 1, tree_.last(v));
      double& far2 = far2_all;
      for (std::int64_t s = tree_.first(u); s <= s1; ++s) {
        for (std::int64_t e = e0; e <= e1; ++e) {
          const double c2 = chord2(g_.point(s), g_.point(e));
          if (c2 > far2) continue;  // skip() would say so
          const double c = std::sqrt(c2);
          const double lo = g_.lower_from_chord(c);
          if (skip(lo)) continue;
          if constexpr (kExact) {
            cands.push_back({s, e, lo});
            ub = std::min(ub, g_.upper_from_chord(c));
            if (cands.size() == kCandidateBatch) measure();
          } else {
            best = {lo, s, e};
            ub = lo;
          }
          far2 = far_chord2(std::min(ub, best.gap_km));
        }
      }
      continue;
    }
    // split the larger node; explore the nearer child pair first (the left one on ties of
    // their smallest chords; compared as roots, the order of the plain search); a child pair
    // with no fix pair s <= b, e >= a is not kept
    Pair c1, c2;
    if (!small_u && (small_v || tree_.count(u) >= tree_.count(v))) {
      c1 = {2 * u, v, 0.0};
      c2 = {2 * u + 1, v, 0.0};
    } else {
      c1 = {u, 2 * v, 0.0};
      c2 = {u, 2 * v + 1, 0.0};
    }
    const auto holds = [&](const Pair& p) {
      return tree_.count(p.u) && tree_.count(p.v) && tree_.first(p.u) <= b && tree_.last(p.v) >= a;
    };
    const bool has1 = holds(c1), has2 = holds(c2);
    if (has1) c1.lb2 = min_chord2(tree_.box(c1.u), tree_.box(c1.v));
    if (has2) c2.lb2 = min_chord2(tree_.box(c2.u), tree_.box(c2.v));
    if (has1 && has2) {
      if (!root_greater(c1.lb2, c2.lb2)) {
        stack.push_back(c2);
        stack.push_back(c1);
      } else {
        stack.push_back(c1);
        stack.push_back(c2);
      }
    } else if (has1) {
      stack.push_back(c1);
    } else if (has2) {
      stack.push_back(c2);
    }
  }
  if constexpr (kExact) measure();
  return best;
}

}  // namespace optiline::xc
