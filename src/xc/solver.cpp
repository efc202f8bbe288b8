// Branch and bound over bounding boxes of turnpoint index ranges (O. Palkovsky, "Paragliding
// Competition Tracklog Optimization", 2010), in the shape of XCSoar's TriangleContest: a
// bound-keyed queue, noexcept hot loops, a status instead of exceptions. Rules: the rule set's
// data (rules.hpp), scored by candidate.cpp after igc-xc-score's encoding.
//
// Admissibility. Every bound is an upper bound on the score of every candidate inside the node:
//  - leg lengths are bounded by the largest chord between the two boxes (exact per axis), turned
//    into a surface distance that is never shorter (TrackGeometry::upper_from_chord);
//  - each bounded leg goes through the same round_to() as the score: rounding is monotone, so
//    round(upper) >= round(exact); sums and the final rounding stay monotone;
//  - minimum distances (closing gap, FAI shortest-leg test) use the smallest chord between boxes,
//    which is a true lower bound even for overlapping boxes;
//  - the closing gap of a node is the exact closest pair of the relaxed prefix/suffix sets.
// A node is pruned for a type when its bound does not beat that type's incumbent, and the search
// reports kOptimal only once the queue is empty.
#include "xc/solver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "xc/free_flight_dp.hpp"

namespace optiline::xc {

namespace {
constexpr std::int64_t kBruteSize = 8;  // a tree node this small is scanned point by point
constexpr std::int64_t kDpPoints = 600;
constexpr std::int64_t kSeedPoints = 110;

struct NodePair {
  std::int64_t u, v;
};
}  // namespace

class TreeQueries final : public TrackQueries {
 public:
  explicit TreeQueries(std::vector<geo::LatLon> track, geo::EarthModel model)
      : g_(std::move(track), model), tree_(g_) {
    const std::int64_t n = g_.size();
    fb_.assign(n, {-1.0, -1});
    fe_.assign(n, {-1.0, -1});
  }

  std::int64_t size() const override { return g_.size(); }
  geo::LatLon latlon(std::int64_t i) const override { return g_.latlon(i); }
  double distance_km(geo::LatLon a, geo::LatLon b) override { return g_.distance_km(a, b); }
  double distance_km(std::int64_t i, std::int64_t j) override { return g_.distance_km(i, j); }

  std::pair<double, std::int64_t> furthest_before(std::int64_t t) override {
    if (fb_[t].second < 0) fb_[t] = furthest<true>(t, 0, t, t);
    return fb_[t];
  }
  std::pair<double, std::int64_t> furthest_after(std::int64_t t) override {
    if (fe_[t].second < 0) fe_[t] = furthest<true>(t, t, g_.size() - 1, t);
    return fe_[t];
  }
  ClosingPair closing(std::int64_t b, std::int64_t a) override {
    if (a <= b) return {0.0, a, a};
    const std::uint64_t key = (static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint64_t>(a);
    auto it = closing_exact_.find(key);
    if (it != closing_exact_.end()) return it->second;
    ClosingPair cp = closest<true>(b, a);
    closing_exact_.emplace(key, cp);
    if (g_.model() == geo::EarthModel::kFaiSphere) closing_lb_.emplace(key, cp.gap_km);
    return cp;
  }
  /** A lower bound on closing(b, a).gap_km, cheaper on WGS84 (chords only). */
  double closing_lower(std::int64_t b, std::int64_t a) noexcept {
    if (a <= b) return 0.0;
    const std::uint64_t key = (static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint64_t>(a);
    auto it = closing_lb_.find(key);
    if (it != closing_lb_.end()) return it->second;
    double v;
    if (g_.model() == geo::EarthModel::kFaiSphere) {
      v = closing(b, a).gap_km;  // exact and chord searches coincide on the sphere
    } else {
      v = closest<false>(b, a).gap_km;
      closing_lb_.emplace(key, v);
    }
    return v;
  }

  /** Per-fix upper bounds on the furthest distance before/after each fix, and their maxima
   *  over every tree node (so the open-distance bound of a range is one lookup). */
  void prepare_furthest_bounds() {
    const std::int64_t n = g_.size();
    fb_ub_.assign(n, 0);
    fe_ub_.assign(n, 0);
    std::vector<std::int64_t> fb_arg(n), fe_arg(n);
    std::int64_t warm = 0;
    for (std::int64_t t = 0; t < n; ++t) {
      const auto [c, arg] = furthest<false>(t, 0, t, warm);
      fb_ub_[t] = g_.upper_from_chord(c);
      fb_arg[t] = warm = arg;
    }
    warm = n - 1;
    for (std::int64_t t = n - 1; t >= 0; --t) {
      const auto [c, arg] = furthest<false>(t, t, n - 1, warm);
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

  /** Box of the points the furthest-start bound of node k's fixes was measured from. */
  const Box3& start_box(std::int64_t k) const noexcept { return start_box_[k]; }
  /** Box of the points the furthest-finish bound of node k's fixes was measured to. */
  const Box3& end_box(std::int64_t k) const noexcept { return end_box_[k]; }

  const TrackGeometry& geometry() const noexcept { return g_; }
  const BoxTree& tree() const noexcept { return tree_; }
  const std::vector<double>& before_upper() const noexcept { return fb_ub_; }
  const std::vector<double>& after_upper() const noexcept { return fe_ub_; }
  double node_before_upper(std::int64_t k) const noexcept { return node_fb_[k]; }
  double node_after_upper(std::int64_t k) const noexcept { return node_fe_[k]; }

 private:
  // Furthest fix from fix t within [lo, hi]: depth-first over the tree, children in order of
  // their bound, pruned by the best so far (seeded with fix `warm`, which must lie in range).
  // kExact: exact distances (returns km); otherwise chords (returns the chord, km).
  template <bool kExact>
  std::pair<double, std::int64_t> furthest(std::int64_t t, std::int64_t lo, std::int64_t hi,
                                           std::int64_t warm) const {
    const Vec3& p = g_.point(t);
    const Box3 pb{{p.x, p.y, p.z}, {p.x, p.y, p.z}};
    warm = std::clamp(warm, lo, hi);
    std::pair<double, std::int64_t> best{
        kExact ? g_.distance_km(t, warm) : chord_km(p, g_.point(warm)), warm};
    std::int64_t stack[128];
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

  // Closest pair s in [0, b], e in [a, n-1] (b < a): depth-first over pairs of tree nodes,
  // pruned by the smallest chord between their boxes. kExact: exact distances; otherwise a
  // chord-derived lower bound.
  template <bool kExact>
  ClosingPair closest(std::int64_t b, std::int64_t a) const {
    const std::int64_t n = g_.size();
    ClosingPair best;
    best.start = b;
    best.finish = a;
    best.gap_km =
        kExact ? g_.distance_km(b, a) : g_.lower_from_chord(chord_km(g_.point(b), g_.point(a)));
    using Pair = NodePair;
    std::vector<Pair>& stack = pair_stack_;
    stack.clear();
    stack.push_back({1, 1});
    while (!stack.empty()) {
      const Pair pr = stack.back();
      stack.pop_back();
      const std::int64_t u = pr.u, v = pr.v;
      if (tree_.count(u) == 0 || tree_.count(v) == 0) continue;
      if (tree_.first(u) > b || tree_.last(v) < a) continue;
      const double lb = g_.lower_from_chord(min_chord_km(tree_.box(u), tree_.box(v)));
      if (lb >= best.gap_km) continue;
      const bool small_u = tree_.count(u) <= kBruteSize, small_v = tree_.count(v) <= kBruteSize;
      if (small_u && small_v) {
        const std::int64_t s1 = std::min(b, tree_.last(u));
        const std::int64_t e0 = std::max(a, tree_.first(v)), e1 = std::min(n - 1, tree_.last(v));
        for (std::int64_t s = tree_.first(u); s <= s1; ++s) {
          for (std::int64_t e = e0; e <= e1; ++e) {
            const double lo = g_.lower_from_chord(chord_km(g_.point(s), g_.point(e)));
            if (lo >= best.gap_km) continue;
            const double d = kExact ? g_.distance_km(s, e) : lo;
            if (d < best.gap_km) best = {d, s, e};
          }
        }
        continue;
      }
      // split the larger node; explore the nearer child pair first
      Pair c1, c2;
      if (!small_u && (small_v || tree_.count(u) >= tree_.count(v))) {
        c1 = {2 * u, v};
        c2 = {2 * u + 1, v};
      } else {
        c1 = {u, 2 * v};
        c2 = {u, 2 * v + 1};
      }
      const auto pair_lb = [&](const Pair& p) {
        if (tree_.count(p.u) == 0 || tree_.count(p.v) == 0)
          return std::numeric_limits<double>::infinity();
        return min_chord_km(tree_.box(p.u), tree_.box(p.v));
      };
      if (pair_lb(c1) <= pair_lb(c2)) {
        stack.push_back(c2);
        stack.push_back(c1);
      } else {
        stack.push_back(c1);
        stack.push_back(c2);
      }
    }
    return best;
  }

  TrackGeometry g_;
  BoxTree tree_;
  std::vector<std::pair<double, std::int64_t>> fb_, fe_;
  std::vector<double> fb_ub_, fe_ub_, node_fb_, node_fe_;
  std::vector<Box3> start_box_, end_box_;
  std::unordered_map<std::uint64_t, ClosingPair> closing_exact_;
  std::unordered_map<std::uint64_t, double> closing_lb_;
  mutable std::vector<NodePair> pair_stack_;
};

namespace {

enum Family : std::uint8_t { kFamilyTriple = 0, kFamilyOar2 = 1, kFamilyOar1 = 2 };

/** One branch-and-bound node: a tree node per turnpoint range (OAR2 uses two). */
struct BBNode {
  double key = 0;  ///< best bound over the types still alive here, points
  std::int32_t r[3] = {1, 1, 1};
  std::uint16_t alive = 0;  ///< bit t: type t may still beat its incumbent here
  std::uint8_t family = 0;
};

struct KeyLess {
  bool operator()(const BBNode& a, const BBNode& b) const noexcept { return a.key < b.key; }
};

Family family_of(FlightKind k) noexcept {
  switch (k) {
    case FlightKind::kOutAndReturn2:
      return kFamilyOar2;
    case FlightKind::kOutAndReturn1:
      return kFamilyOar1;
    default:
      return kFamilyTriple;
  }
}

/** Keeps every stride-th item, halving the kept set and doubling the stride when full, so a
 *  trace of any length is a deterministic, evenly spread sample of bounded size. */
template <typename T>
class Sampler {
 public:
  explicit Sampler(std::size_t cap) : cap_(std::max<std::size_t>(cap, 2)) {}
  bool want() noexcept { return (seen_++ % stride_) == 0; }
  void keep(T item) {
    items_.push_back(std::move(item));
    if (items_.size() >= cap_) {
      std::vector<T> half;
      for (std::size_t i = 0; i < items_.size(); i += 2) half.push_back(std::move(items_[i]));
      items_ = std::move(half);
      stride_ *= 2;
    }
  }
  std::vector<T> take() { return std::move(items_); }

 private:
  std::size_t cap_;
  std::uint64_t seen_ = 0, stride_ = 1;
  std::vector<T> items_;
};

}  // namespace

/** One run of the search (state that lives only while solving). */
class Search {
 public:
  Search(TreeQueries& q, const RuleSet& rules, const SolverOptions& opt)
      : q_(q),
        g_(q.geometry()),
        tree_(q.tree()),
        rules_(rules),
        opt_(opt),
        nodes_trace_(opt.trace_max_nodes),
        samples_(opt.trace_max_samples) {
    const std::size_t nt = rules_.types.size();
    half_unit_ = 0.5 * std::pow(10.0, -rules_.leg_decimals) * (1 + 1e-9) + 1e-12;
    inc_.assign(nt, 0.0);
    best_.assign(nt, CandidateScore{});
    found_.assign(nt, false);
    for (std::size_t t = 0; t < nt; ++t) {
      const Family f = family_of(rules_.types[t].kind);
      family_mask_[f] |= static_cast<std::uint16_t>(1u << t);
      if (rules_.types[t].kind == FlightKind::kOpenDistance) has_open_ = true;
    }
    if (opt_.trace) build_latlon_boxes();
  }

  SolverResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    if (has_open_) q_.prepare_furthest_bounds();
    if (opt_.seed_incumbents) seed();
    for (std::uint8_t f = 0; f < 3; ++f) {
      if (!family_mask_[f]) continue;
      BBNode root;
      root.family = f;
      root.alive = family_mask_[f];
      if (bound(root) > 0) push(root);
    }
    bool stopped = false;
    while (!heap_.empty() && !stopped) {
      std::pop_heap(heap_.begin(), heap_.end(), KeyLess{});
      BBNode node = heap_.back();
      heap_.pop_back();
      if (!beats_incumbent(node)) {
        record(node, model::XcNodeOutcome::kPruned);
        continue;
      }
      // Dive: follow the better child down to a leaf, queueing the other one.
      for (;;) {
        if (is_leaf(node)) {
          evaluate_leaf(node);
          break;
        }
        if (limit_reached(t0)) {
          push(node);
          stopped = true;
          break;
        }
        BBNode kids[2];
        const int nk = split(node, kids);
        ++nodes_;
        record(node, model::XcNodeOutcome::kExpanded);
        if (opt_.trace && (nodes_ % 64) == 0) sample_bound();
        int alive = 0;
        BBNode live[2];
        for (int i = 0; i < nk; ++i) {
          if (bound(kids[i]) > 0 && kids[i].alive) {
            live[alive++] = kids[i];
          } else {
            record(kids[i], model::XcNodeOutcome::kPruned);
          }
        }
        if (alive == 0) break;
        if (alive == 2) {
          if (live[1].key > live[0].key) std::swap(live[0], live[1]);
          push(live[1]);
        }
        node = live[0];
      }
    }
    if (opt_.trace) sample_bound();
    SolverResult res;
    res.nodes = nodes_;
    res.leaves = leaves_;
    const std::size_t nt = rules_.types.size();
    std::vector<double> open_ub(nt, 0.0);  // best bound still queued per type
    for (const BBNode& n : heap_) {
      for (std::size_t t = 0; t < nt; ++t) {
        if ((n.alive >> t) & 1u) open_ub[t] = std::max(open_ub[t], n.key);
      }
    }
    bool any_limit = false, any_found = false;
    for (std::size_t t = 0; t < nt; ++t) {
      TypeSolution ts;
      ts.found = found_[t];
      ts.best = best_[t];
      ts.upper_bound = std::max(inc_[t], open_ub[t]);
      if (open_ub[t] > floor(t)) {
        ts.status = SolveStatus::kLimit;
        any_limit = true;
      } else if (!opt_.prove_all_types && inc_[t] < overall_) {
        ts.status = SolveStatus::kDominated;  // proven only not to beat the overall best
      } else {
        ts.status = found_[t] ? SolveStatus::kOptimal : SolveStatus::kNoSolution;
      }
      if (!opt_.prove_all_types) ts.upper_bound = std::max(ts.upper_bound, overall_);
      any_found = any_found || found_[t];
      res.upper_bound = std::max(res.upper_bound, ts.upper_bound);
      res.types.push_back(std::move(ts));
    }
    res.status = any_limit ? SolveStatus::kLimit
                           : (any_found ? SolveStatus::kOptimal : SolveStatus::kNoSolution);
    res.solve_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    res.trace_nodes = nodes_trace_.take();
    res.bound_history = samples_.take();
    return res;
  }

 private:
  double R(double km) const noexcept { return round_to(km, rules_.leg_decimals); }
  double F(double km) const noexcept { return round_to(km, rules_.final_decimals); }

  void push(const BBNode& n) {
    heap_.push_back(n);
    std::push_heap(heap_.begin(), heap_.end(), KeyLess{});
  }

  /** What a node must beat for type t: its incumbent, or (unless every type is to be proven)
   *  the overall best, since a type below it cannot change the score. */
  double floor(std::size_t t) const noexcept {
    return opt_.prove_all_types ? inc_[t] : std::max(inc_[t], overall_);
  }

  bool beats_incumbent(const BBNode& n) const noexcept {
    for (std::size_t t = 0; t < inc_.size(); ++t) {
      if (((n.alive >> t) & 1u) && n.key > floor(t)) return true;
    }
    return false;
  }

  bool limit_reached(std::chrono::steady_clock::time_point t0) const noexcept {
    if (opt_.max_nodes > 0 && nodes_ >= opt_.max_nodes) return true;
    // Twice the size: the vector may double its capacity on the next push.
    if (opt_.max_queue_bytes > 0 && 2 * heap_.size() * sizeof(BBNode) >= opt_.max_queue_bytes)
      return true;
    if (opt_.max_time_s > 0 && (nodes_ & 255) == 0) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s >= opt_.max_time_s) return true;
    }
    return false;
  }

  int ranges(const BBNode& n) const noexcept { return n.family == kFamilyOar2 ? 2 : 3; }

  bool is_leaf(const BBNode& n) const noexcept {
    for (int i = 0; i < ranges(n); ++i) {
      if (tree_.count(n.r[i]) != 1) return false;
    }
    return true;
  }

  bool ordered(const BBNode& n) const noexcept {
    const std::int64_t f0 = tree_.first(n.r[0]), f1 = tree_.first(n.r[1]);
    if (f0 > tree_.last(n.r[1])) return false;
    if (ranges(n) == 3 && std::max(f0, f1) > tree_.last(n.r[2])) return false;
    return true;
  }

  int split(const BBNode& n, BBNode kids[2]) const noexcept {
    int pick = -1;
    double best = -1;
    std::int64_t best_count = 0;
    for (int i = 0; i < ranges(n); ++i) {
      const std::int64_t c = tree_.count(n.r[i]);
      if (c <= 1) continue;
      const double d = tree_.diagonal2(n.r[i]);
      if (d > best || (d == best && c > best_count)) best = d, best_count = c, pick = i;
    }
    int nk = 0;
    for (int side = 0; side < 2; ++side) {
      BBNode k = n;
      k.r[pick] = 2 * n.r[pick] + side;
      if (tree_.count(k.r[pick]) == 0 || !ordered(k)) continue;
      kids[nk++] = k;
    }
    return nk;
  }

  /** Sets n.alive (types whose bound beats their incumbent) and n.key; returns n.key. */
  double bound(BBNode& n) noexcept {
    const std::uint16_t in = n.alive;
    std::uint16_t out = 0;
    double key = 0;
    const Box3& b0 = tree_.box(n.r[0]);
    const Box3& b1 = tree_.box(n.r[1]);
    const Box3& b2 = tree_.box(n.r[2]);
    const auto up = [&](const Box3& a, const Box3& b) {
      return g_.upper_from_chord(max_chord_km(a, b));
    };
    const auto lo = [&](const Box3& a, const Box3& b) {
      return g_.lower_from_chord(min_chord_km(a, b));
    };
    double u01 = -1, u12 = -1, u20 = -1, l01 = -1, l12 = -1, l20 = -1, gap = -1, path_mid = -1,
           path_all = -1;
    const std::int64_t last0 = tree_.last(n.r[0]);
    for (std::size_t t = 0; t < rules_.types.size(); ++t) {
      if (!((in >> t) & 1u)) continue;
      const FlightType& ty = rules_.types[t];
      double b = 0;
      switch (ty.kind) {
        case FlightKind::kOpenDistance: {
          if (u01 < 0) u01 = up(b0, b1), u12 = up(b1, b2);
          const double r = ty.cylinder_radius_km;
          double middle = std::max(0.0, R(u01) - 2 * r) + std::max(0.0, R(u12) - 2 * r);
          if (r == 0) {
            // The two middle legs share t2: on a straight stretch the independent maxima
            // overstate them by twice the box, the shared-vertex bound does not.
            if (path_mid < 0) path_mid = shared_vertex_bound(b0, b1, b2);
            middle = std::min(middle, path_mid + 2 * half_unit_);
          }
          double sum = std::max(0.0, R(q_.node_before_upper(n.r[0])) - r) + middle +
                       std::max(0.0, R(q_.node_after_upper(n.r[2])) - r);
          if (F(F(sum) * ty.multiplier) > floor(t)) {
            // Not pruned by the per-leg bound: try the path bound, which keeps each turnpoint
            // at one point of its box for both of its legs. With cylinders each leg is
            // max(0, round(x) - cut) <= round(x) - cut + (cut if x may fall below cut).
            if (path_all < 0) path_all = corner_path_bound(n);
            double path = path_all + 4 * half_unit_;
            if (r > 0) {
              if (l01 < 0) l01 = lo(b0, b1), l12 = lo(b1, b2), l20 = lo(b2, b0);
              const double first_lo =
                  g_.lower_from_chord(min_chord_km(tree_.box(tree_.leaves()), b0));
              const double last_lo =
                  g_.lower_from_chord(min_chord_km(b2, tree_.box(tree_.leaves() + g_.size() - 1)));
              const double lows[4] = {first_lo, l01, l12, last_lo};
              const double cuts[4] = {r, 2 * r, 2 * r, r};
              for (int i = 0; i < 4; ++i) path -= lows[i] >= cuts[i] ? cuts[i] : 0.0;
            }
            sum = std::min(sum, path);
          }
          const double d = F(sum);
          if (d < ty.min_distance_km) break;
          b = F(d * ty.multiplier);
          break;
        }
        case FlightKind::kTriangle: {
          if (u01 < 0) u01 = up(b0, b1), u12 = up(b1, b2);
          if (u20 < 0) u20 = up(b2, b0);
          const double r2 = 2 * ty.cylinder_radius_km;
          const double a0 = std::max(0.0, R(u01) - r2), a1 = std::max(0.0, R(u12) - r2),
                       a2 = std::max(0.0, R(u20) - r2);
          double d = F(a0 + a1 + a2);
          if (ty.min_leg_fraction > 0 || ty.max_leg_fraction > 0) {
            if (l01 < 0) l01 = lo(b0, b1), l12 = lo(b1, b2), l20 = lo(b2, b0);
            const double m0 = std::max(0.0, R(l01) - r2), m1 = std::max(0.0, R(l12) - r2),
                         m2 = std::max(0.0, R(l20) - r2);
            const double dmin = F(m0 + m1 + m2);
            if (ty.min_leg_fraction > 0) {
              const double umin = std::min({a0, a1, a2});
              if (umin < ty.min_leg_fraction * dmin * (1 - 1e-12)) break;
              d = std::min(d, umin / ty.min_leg_fraction * (1 + 1e-12) + 1e-12);
            }
            if (ty.max_leg_fraction > 0 &&
                std::max({m0, m1, m2}) > ty.max_leg_fraction * d * (1 + 1e-12) + 1e-12) {
              break;
            }
          }
          if (d <= 0 || d < ty.min_distance_km) break;
          if (gap < 0) gap = q_.closing_lower(last0, tree_.first(n.r[2]));
          b = closed_bound(ty, d, gap);
          break;
        }
        case FlightKind::kOutAndReturn2: {
          if (u01 < 0) u01 = up(b0, b1);
          const double d = F(2 * R(u01));
          if (d <= 0 || d < ty.min_distance_km) break;
          if (gap < 0) gap = q_.closing_lower(last0, tree_.first(n.r[1]));
          b = closed_bound(ty, d, gap);
          break;
        }
        case FlightKind::kOutAndReturn1: {
          // r[0] start, r[1] turnpoint, r[2] finish. The closing limit is fixed (rules.cpp
          // enforces it), so a valid start/finish pair is at most `limit` apart, and the turn
          // at their midpoint is then within limit/2 of the start and inside the averaged box.
          const double limit = closing_limit_km(rules_, ty, 0);
          const double gse = lo(b0, b2);
          if (gse > limit) break;
          Box3 mid;
          for (int a = 0; a < 3; ++a) {
            mid.lo[a] = (b0.lo[a] + b2.lo[a]) / 2;
            mid.hi[a] = (b0.hi[a] + b2.hi[a]) / 2;
          }
          const double via_mid = g_.upper_from_chord(max_chord_km(b1, mid) + 1e-3);
          const double via_ends =
              std::min(up(b1, b0), up(b1, b2)) + std::min(up(b0, b2), limit + 0.01) * 0.505 + 1e-6;
          const double d = F(2 * R(std::min(via_mid, via_ends)));
          if (d <= 0 || d < ty.min_distance_km) break;
          b = closed_bound(ty, d, gse);
          break;
        }
      }
      if (b > floor(t)) {
        out |= static_cast<std::uint16_t>(1u << t);
        if (b > key) key = b, key_type_ = t;
      }
    }
    n.alive = out;
    n.key = key;
    return key;
  }

  /** max over t1 in a, t2 in m, t3 in b of d(t1, t2) + d(t2, t3), bounded above: for fixed
   *  ends, f(maxchord(a, p)) + f(maxchord(p, b)) is convex in p (f = chord-to-arc bound, convex
   *  and increasing), so its maximum over the box m is at one of m's 8 corners. */
  double shared_vertex_bound(const Box3& a, const Box3& m, const Box3& b) const noexcept {
    double best = 0;
    for (int c = 0; c < 8; ++c) {
      const double x = (c & 1) ? m.hi[0] : m.lo[0];
      const double y = (c & 2) ? m.hi[1] : m.lo[1];
      const double z = (c & 4) ? m.hi[2] : m.lo[2];
      const Box3 v{{x, y, z}, {x, y, z}};
      best = std::max(
          best, g_.upper_from_chord(max_chord_km(a, v)) + g_.upper_from_chord(max_chord_km(v, b)));
    }
    return best;
  }

  /** Upper bound on start..t1..t2..t3..finish over the node, through the corners of the boxes:
   *  the start lies in start_box(r0), the finish in end_box(r2), and the length is convex in
   *  each turnpoint's position (sum of convex chord-to-arc bounds of convex chord lengths), so
   *  its maximum over a product of boxes is at a combination of corners; a DP over the 8
   *  corners of each box finds it. */
  double corner_path_bound(const BBNode& n) const noexcept {
    const Box3& sb = q_.start_box(n.r[0]);
    const Box3& eb = q_.end_box(n.r[2]);
    Vec3 c[3][8];
    for (int k = 0; k < 3; ++k) {
      const Box3& b = tree_.box(n.r[k]);
      for (int i = 0; i < 8; ++i) {
        c[k][i] = {(i & 1) ? b.hi[0] : b.lo[0], (i & 2) ? b.hi[1] : b.lo[1],
                   (i & 4) ? b.hi[2] : b.lo[2]};
      }
    }
    const auto to_box = [](const Vec3& v) { return Box3{{v.x, v.y, v.z}, {v.x, v.y, v.z}}; };
    double first[8], last[8];
    for (int i = 0; i < 8; ++i) {
      first[i] = g_.upper_from_chord(max_chord_km(sb, to_box(c[0][i])));
      last[i] = g_.upper_from_chord(max_chord_km(to_box(c[2][i]), eb));
    }
    double best = 0;
    for (int j = 0; j < 8; ++j) {
      double left = 0, right = 0;
      for (int i = 0; i < 8; ++i) {
        left = std::max(left, first[i] + g_.upper_from_chord(chord_km(c[0][i], c[1][j])));
        right = std::max(right, g_.upper_from_chord(chord_km(c[1][j], c[2][i])) + last[i]);
      }
      best = std::max(best, left + right);
    }
    return best;
  }

  /** The bound of a closed type at distance bound `d` with closing gap at least `gap`. */
  double closed_bound(const FlightType& ty, double d, double gap) const noexcept {
    const double limit = closing_limit_km(rules_, ty, d);
    if (gap > limit) return 0;
    const double pen = gap > ty.closing.free_km ? R(gap) : 0.0;
    return std::max(0.0, F((d - pen) * ty.multiplier));
  }

  void offer(std::size_t t, CandidateScore c) {
    if (!c.valid || c.score <= inc_[t]) return;
    inc_[t] = c.score;
    overall_ = std::max(overall_, c.score);
    found_[t] = true;
    best_[t] = std::move(c);
  }

  void evaluate(std::uint8_t family, std::uint16_t mask, std::int64_t i0, std::int64_t i1,
                std::int64_t i2) {
    for (std::size_t t = 0; t < rules_.types.size(); ++t) {
      if (!((mask >> t) & 1u) || family_of(rules_.types[t].kind) != family) continue;
      const FlightType& ty = rules_.types[t];
      switch (ty.kind) {
        case FlightKind::kOpenDistance:
          offer(t, score_open(rules_, ty, q_, i0, i1, i2));
          break;
        case FlightKind::kTriangle:
          offer(t, score_triangle(rules_, ty, q_, i0, i1, i2));
          break;
        case FlightKind::kOutAndReturn2:
          offer(t, score_out_and_return2(rules_, ty, q_, i0, i1));
          break;
        case FlightKind::kOutAndReturn1:
          offer(t, score_out_and_return1(rules_, ty, q_, i0, i1, i2));
          break;
      }
    }
  }

  void evaluate_leaf(const BBNode& n) {
    ++leaves_;
    const double before = best_score();
    evaluate(n.family, n.alive, tree_.first(n.r[0]), tree_.first(n.r[1]),
             n.family == kFamilyOar2 ? 0 : tree_.first(n.r[2]));
    if (best_score() > before) record(n, model::XcNodeOutcome::kSolution);
  }

  double best_score() const noexcept {
    double b = 0;
    for (double v : inc_) b = std::max(b, v);
    return b;
  }

  /** Incumbents before the search: the thinned free-flight DP (open types and, on the same
   *  turnpoints, triangles), then a thinned exhaustive search for closed types. */
  void seed() {
    const std::int64_t n = g_.size();
    const std::uint16_t all = static_cast<std::uint16_t>((1u << rules_.types.size()) - 1);
    if (has_open_) {
      const DpTuple dp = free_flight_dp(g_, q_.before_upper(), q_.after_upper(), kDpPoints);
      evaluate(kFamilyTriple, all, dp.t1, dp.t2, dp.t3);
    }
    const std::vector<std::int64_t> idx = thin_indices(n, kSeedPoints);
    const std::size_t m = idx.size();
    if (m < 2) return;
    std::vector<double> d(m * m), gap(m * m, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        d[i * m + j] = g_.upper_from_chord(chord_km(g_.point(idx[i]), g_.point(idx[j])));
      }
    }
    // gap[i][k] = min over thinned s <= i, e >= k of d(s, e): an upper bound on the true gap
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = m; k-- > i;) {
        double v = d[i * m + k];
        if (i > 0) v = std::min(v, gap[(i - 1) * m + k]);
        if (k + 1 < m) v = std::min(v, gap[i * m + k + 1]);
        gap[i * m + k] = v;
      }
    }
    const std::size_t nt = rules_.types.size();
    std::vector<double> best(nt, 0);
    std::vector<std::array<std::int64_t, 3>> arg(nt, {-1, -1, -1});
    const auto closes = [&](const FlightType& ty, double dist, double g) {
      if (g > std::max(ty.closing.fixed_km, ty.closing.relative * dist)) return -1.0;
      return (dist - (g > ty.closing.free_km ? g : 0.0)) * ty.multiplier;
    };
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = i; k < m; ++k) {
        const double g = gap[i * m + k];
        for (std::size_t t = 0; t < nt; ++t) {
          const FlightType& ty = rules_.types[t];
          if (ty.kind != FlightKind::kOutAndReturn2) continue;
          const double dist = 2 * d[i * m + k];
          const double s = dist >= ty.min_distance_km ? closes(ty, dist, g) : -1;
          if (s > best[t]) best[t] = s, arg[t] = {idx[i], idx[k], 0};
        }
        for (std::size_t j = i; j <= k; ++j) {
          const double a = d[i * m + j], b = d[j * m + k], c = d[k * m + i];
          const double p = a + b + c;
          if (p <= 0) continue;
          const double shortest = std::min({a, b, c}), longest = std::max({a, b, c});
          for (std::size_t t = 0; t < nt; ++t) {
            const FlightType& ty = rules_.types[t];
            if (ty.kind != FlightKind::kTriangle) continue;
            const double dist = p - 6 * ty.cylinder_radius_km;
            if (dist < ty.min_distance_km) continue;
            if (ty.min_leg_fraction > 0 && shortest < ty.min_leg_fraction * p) continue;
            if (ty.max_leg_fraction > 0 && longest > ty.max_leg_fraction * p) continue;
            const double s = closes(ty, dist, g);
            if (s > best[t]) best[t] = s, arg[t] = {idx[i], idx[j], idx[k]};
          }
        }
      }
    }
    for (std::size_t t = 0; t < nt; ++t) {
      if (arg[t][0] < 0) continue;
      const std::uint16_t bit = static_cast<std::uint16_t>(1u << t);
      evaluate(family_of(rules_.types[t].kind), bit, arg[t][0], arg[t][1], arg[t][2]);
    }
  }

  void build_latlon_boxes() {
    const std::int64_t slots = tree_.slots(), L = tree_.leaves();
    latlon_boxes_.assign(slots, model::XcBox{90, -90, 180, -180, 0, -1});
    for (std::int64_t i = 0; i < g_.size(); ++i) {
      const geo::LatLon p = g_.latlon(i);
      latlon_boxes_[L + i] = {p.lat_deg, p.lat_deg, p.lon_deg, p.lon_deg, i, i};
    }
    for (std::int64_t k = L - 1; k >= 1; --k) {
      model::XcBox& b = latlon_boxes_[k];
      for (const model::XcBox& c : {latlon_boxes_[2 * k], latlon_boxes_[2 * k + 1]}) {
        if (c.last < c.first) continue;
        b.lat_min = std::min(b.lat_min, c.lat_min);
        b.lat_max = std::max(b.lat_max, c.lat_max);
        b.lon_min = std::min(b.lon_min, c.lon_min);
        b.lon_max = std::max(b.lon_max, c.lon_max);
      }
      b.first = tree_.first(k);
      b.last = tree_.last(k);
    }
  }

  void record(const BBNode& n, model::XcNodeOutcome outcome) {
    if (!opt_.trace || !nodes_trace_.want()) return;
    model::XcSearchNode s;
    std::size_t t = 0;
    if (n.alive) {
      t = key_type_;
      for (std::size_t i = 0; i < rules_.types.size(); ++i) {
        if ((n.alive >> i) & 1u) {
          t = i;
          break;
        }
      }
    } else {
      while (t + 1 < rules_.types.size() && family_of(rules_.types[t].kind) != n.family) ++t;
    }
    s.type = rules_.types[t].code;
    for (int i = 0; i < ranges(n); ++i) s.boxes.push_back(latlon_boxes_[n.r[i]]);
    s.bound = n.key;
    s.outcome = outcome;
    nodes_trace_.keep(std::move(s));
  }

  void sample_bound() {
    if (!samples_.want()) return;
    double ub = best_score();
    if (!heap_.empty()) ub = std::max(ub, heap_.front().key);
    samples_.keep(model::XcBoundSample{nodes_, ub, best_score()});
  }

  TreeQueries& q_;
  const TrackGeometry& g_;
  const BoxTree& tree_;
  const RuleSet& rules_;
  const SolverOptions& opt_;
  std::vector<double> inc_;
  double overall_ = 0;    // best score over all types
  double half_unit_ = 0;  // half the leg rounding unit: round_to(x) <= x + half_unit_
  std::vector<CandidateScore> best_;
  std::vector<bool> found_;
  std::uint16_t family_mask_[3] = {0, 0, 0};
  bool has_open_ = false;
  std::vector<BBNode> heap_;
  std::int64_t nodes_ = 0, leaves_ = 0;
  std::size_t key_type_ = 0;
  std::vector<model::XcBox> latlon_boxes_;
  Sampler<model::XcSearchNode> nodes_trace_;
  Sampler<model::XcBoundSample> samples_;
};

Solver::Solver(std::vector<geo::LatLon> track, const RuleSet& rules)
    : q_(std::make_unique<TreeQueries>(std::move(track), rules.earth)), rules_(rules) {}

Solver::~Solver() = default;

SolverResult Solver::solve(const SolverOptions& options) {
  Search search(*q_, rules_, options);
  return search.run();
}

TrackQueries& Solver::queries() noexcept { return *q_; }

const BoxTree& Solver::tree() const noexcept { return q_->tree(); }

}  // namespace optiline::xc
