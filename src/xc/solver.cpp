// Branch and bound over bounding boxes of turnpoint index ranges (O. Palkovsky, "Paragliding
// Competition Tracklog Optimization", 2010), in the shape of XCSoar's TriangleContest: a
// bound-keyed queue, noexcept hot loops, a status instead of exceptions. Rules: the rule set's
// data (rules.hpp), scored by candidate.cpp after igc-xc-score's encoding.
//
// The parts, each in its own file: the track queries from the box tree (tree_queries), the
// node bounds, one per flight kind, with their admissibility argument (node_bounds), the first
// incumbents (seeding), the sampled record for the search plate (search_trace); here the search
// loop: best-first with depth-first dives, pruned per type against that type's floor. A node is
// pruned for a type when its bound does not beat that type's incumbent, and the search reports
// kOptimal only once the queue is empty.
#include "xc/solver.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "xc/free_flight_dp.hpp"

#include "xc/node_bounds.hpp"
#include "xc/search_node.hpp"
#include "xc/search_trace.hpp"
#include "xc/seeding.hpp"
#include "xc/tree_queries.hpp"

namespace optiline::xc {

/** One run of the search (state that lives only while solving). */
class Search {
 public:
  Search(TreeQueries& q, const RuleSet& rules, const SolverOptions& opt)
      : q_(q),
        tree_(q.tree()),
        rules_(rules),
        opt_(opt),
        bounds_(q, rules),
        trace_(opt.trace, q.geometry(), q.tree(), rules, opt.trace_max_nodes,
               opt.trace_max_samples) {
    const std::size_t nt = rules_.types.size();
    inc_.assign(nt, 0.0);
    floors_.assign(nt, 0.0);
    best_.assign(nt, CandidateScore{});
    found_.assign(nt, false);
    for (std::size_t t = 0; t < nt; ++t) {
      const Family f = family_of(rules_.types[t].kind);
      family_mask_[f] |= static_cast<std::uint16_t>(1u << t);
      if (rules_.types[t].kind == FlightKind::kOpenDistance) has_open_ = true;
    }
    ceilings_.assign(nt, std::numeric_limits<double>::infinity());
    const double n = static_cast<double>(q_.size());
    ceiling_at_nodes_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(n * n / kCeilingCost));
  }

  SolverResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    const auto ms_since = [](std::chrono::steady_clock::time_point a) {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a)
          .count();
    };
    if (has_open_) q_.prepare_furthest_bounds();
    const double bounds_ms = ms_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    if (opt_.seed_incumbents) {
      for (const Seed& s : seed_candidates(q_, rules_))
        evaluate(s.family, s.mask, s.i0, s.i1, s.i2);
    }
    const double seed_ms = ms_since(t1);
    for (std::uint8_t f = 0; f < 3; ++f) {
      if (!family_mask_[f]) continue;
      BBNode root;
      root.family = f;
      root.alive = family_mask_[f];
      if (bounds_.bound(root, floors_) > 0) push(root);
    }
    search(t0);
    if (trace_.enabled()) sample_bound();
    SolverResult res = result();
    res.solve_ms = ms_since(t0);
    res.bounds_ms = bounds_ms;
    res.seed_ms = seed_ms;
    res.trace_nodes = trace_.take_nodes();
    res.bound_history = trace_.take_samples();
    return res;
  }

 private:
  /** Pops the best node and dives to a leaf along the better child, queueing the other; returns
   *  true when a limit stopped it (the unfinished node goes back on the queue). */
  bool search(std::chrono::steady_clock::time_point t0) {
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), KeyLess{});
      BBNode node = heap_.back();
      heap_.pop_back();
      if (!beats_floor(node)) {
        trace_.record(node, model::XcNodeOutcome::kPruned);
        continue;
      }
      for (;;) {
        if (is_leaf(node)) {
          evaluate_leaf(node);
          break;
        }
        if (limit_reached(t0)) {
          push(node);
          return true;
        }
        BBNode kids[2];
        const int nk = split(node, kids);
        if (++nodes_ == ceiling_at_nodes_ && has_open_) apply_open_ceilings();
        trace_.record(node, model::XcNodeOutcome::kExpanded);
        if (trace_.enabled() && (nodes_ % 64) == 0) sample_bound();
        int alive = 0;
        BBNode live[2];
        for (int i = 0; i < nk; ++i) {
          if (bounds_.bound(kids[i], floors_, &node) > 0 && kids[i].alive) {
            live[alive++] = kids[i];
          } else {
            trace_.record(kids[i], model::XcNodeOutcome::kPruned);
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
    return false;
  }

  /** Each type's best, bound and status from the incumbents and what is still queued. */
  SolverResult result() const {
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
      if (open_ub[t] > floors_[t]) {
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
    return res;
  }

  void push(const BBNode& n) {
    heap_.push_back(n);
    std::push_heap(heap_.begin(), heap_.end(), KeyLess{});
  }

  /** What a node must beat for each type: its incumbent, or (unless every type is to be proven)
   *  the overall best, since a type below it cannot change the score; nothing once the
   *  incumbent has reached the type's ceiling (apply_open_ceilings). */
  void update_floors() noexcept {
    for (std::size_t t = 0; t < inc_.size(); ++t) {
      floors_[t] = inc_[t] >= ceilings_[t]
                       ? std::numeric_limits<double>::infinity()
                       : (opt_.prove_all_types ? inc_[t] : std::max(inc_[t], overall_));
    }
  }

  /** The rounding ceiling of each open-distance type (src/xc/README.md §Algorithm): the whole
   *  track's dynamic program bounds every candidate's score, so an incumbent that reaches it is
   *  optimal and the type's nodes need no more expanding. Run once the search has expanded
   *  n^2 / kCeilingCost nodes (the program costs about that many nodes' work), which only a
   *  proof that degenerates into enumeration reaches (a straight glide, where the per-leg
   *  rounding allowance keeps every turnpoint placement open). A node is pruned when its bound
   *  does not beat the incumbent and the search keeps the first candidate strictly above it, so
   *  closing a type whose incumbent nothing can beat changes no answer, only the node count. */
  void apply_open_ceilings() {
    for (std::size_t t = 0; t < rules_.types.size(); ++t) {
      const FlightType& ty = rules_.types[t];
      if (ty.kind != FlightKind::kOpenDistance) continue;
      const double sum = free_flight_ceiling_km(q_.geometry(), q_.before_upper(), q_.after_upper(),
                                                rules_.leg_decimals, ty.cylinder_radius_km);
      const double d = round_to(sum, rules_.final_decimals);
      ceilings_[t] = ty.scores_distance(d) ? round_to(d * ty.multiplier, rules_.final_decimals) : 0;
    }
    update_floors();
  }

  bool beats_floor(const BBNode& n) const noexcept {
    for (std::size_t t = 0; t < inc_.size(); ++t) {
      if (((n.alive >> t) & 1u) && n.key > floors_[t]) return true;
    }
    return false;
  }

  bool limit_reached(std::chrono::steady_clock::time_point t0) const noexcept {
    if (opt_.max_nodes > 0 && nodes_ >= opt_.max_nodes) return true;
    // Twice the size: the vector may double its capacity on the next push.
    if (opt_.max_queue_bytes > 0 && 2 * heap_.size() * sizeof(BBNode) >= opt_.max_queue_bytes)
      return true;
    // The clock is read every 256 nodes, not at every node.
    if (opt_.max_time_s > 0 && (nodes_ & 255) == 0) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s >= opt_.max_time_s) return true;
    }
    return false;
  }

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

  /** Splits the range with the largest box (ties: the most fixes); drops children whose
   *  ranges cannot be in time order. */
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

  void offer(std::size_t t, CandidateScore c) {
    if (!c.valid || c.score <= inc_[t]) return;
    inc_[t] = c.score;
    overall_ = std::max(overall_, c.score);
    found_[t] = true;
    best_[t] = std::move(c);
    update_floors();
  }

  /** Scores fixes i0, i1, i2 exactly for the types of `mask` in `family`. */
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
    const double before = overall_;
    evaluate(n.family, n.alive, tree_.first(n.r[0]), tree_.first(n.r[1]),
             n.family == kFamilyOar2 ? 0 : tree_.first(n.r[2]));
    if (overall_ > before) trace_.record(n, model::XcNodeOutcome::kSolution);
  }

  void sample_bound() {
    trace_.sample_bound(nodes_, overall_, heap_.empty() ? 0.0 : heap_.front().key);
  }

  TreeQueries& q_;
  const BoxTree& tree_;
  const RuleSet& rules_;
  const SolverOptions& opt_;
  NodeBounds bounds_;
  SearchTrace trace_;
  std::vector<double> inc_;       // best score found per type
  std::vector<double> floors_;    // what a node must beat per type (update_floors)
  std::vector<double> ceilings_;  // per type: no candidate scores above it (apply_open_ceilings)
  // The rounding ceiling costs about n^2 / kCeilingCost nodes' work (a node: ~1 000
  // instructions of bounds; a pair of the program: ~30).
  static constexpr double kCeilingCost = 32;
  std::int64_t ceiling_at_nodes_ = 0;
  double overall_ = 0;  // best score over all types
  std::vector<CandidateScore> best_;
  std::vector<bool> found_;
  std::uint16_t family_mask_[3] = {0, 0, 0};
  bool has_open_ = false;
  std::vector<BBNode> heap_;
  std::int64_t nodes_ = 0, leaves_ = 0;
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
