#pragma once
/** Exact XC optimisation by branch and bound over bounding boxes of turnpoint index ranges
 *  (O. Palkovsky, "Paragliding Competition Tracklog Optimization", 2010; the shape of XCSoar's
 *  Engine/Contest/Solvers/TriangleContest). One best-first search with depth-first dives serves
 *  every flight type of a rule set: a node holds one index range per turnpoint, its bound is the
 *  best score any type could reach inside it (admissible: computed from chord bounds with the
 *  same per-leg and final rounding as the score), and it is pruned per type against that type's
 *  incumbent. The first incumbents come from a thinned free-flight DP and a thinned exhaustive
 *  search. Status kOptimal only when the queue is exhausted. */
#include <cstdint>
#include <memory>
#include <vector>

#include "model/xc_score.hpp"
#include "xc/box_tree.hpp"
#include "xc/candidate.hpp"
#include "xc/rules.hpp"

namespace optiline::xc {

/** How a search ended (the model's status): kDominated: the type was only proven unable to beat
 *  the overall best (its solution is the best found; its upper bound is the overall best score). */
using SolveStatus = model::XcStatus;

/** Search limits and tracing. */
struct SolverOptions {
  double max_time_s = 0;                               ///< 0: no limit, s
  std::int64_t max_nodes = 0;                          ///< expanded nodes; 0: no limit
  std::size_t max_queue_bytes = std::size_t{1} << 30;  ///< open-node queue memory; 0: no limit
  bool prove_all_types = false;  ///< prove every type's optimum, not only the overall best
  bool seed_incumbents = true;   ///< false (tests): no DP/thinned seeds, the search finds all
  bool trace = false;            ///< record sampled nodes and the bound history
  std::size_t trace_max_nodes = 2000;
  std::size_t trace_max_samples = 1000;
};

/** The best solution of one flight type. */
struct TypeSolution {
  bool found = false;
  CandidateScore best;
  double upper_bound = 0;  ///< proven bound on this type's score, points
  SolveStatus status = SolveStatus::kNoSolution;
};

/** Everything one search found. */
struct SolverResult {
  std::vector<TypeSolution> types;                ///< parallel to RuleSet::types
  SolveStatus status = SolveStatus::kNoSolution;  ///< kLimit if any type is unproven
  double upper_bound = 0;                         ///< over all types, points
  std::int64_t nodes = 0;                         ///< expanded branch-and-bound nodes
  std::int64_t leaves = 0;                        ///< fully specified candidates scored
  double solve_ms = 0;                            ///< the whole solve, ms
  double bounds_ms = 0;  ///< of which the per-fix furthest-distance bounds, ms
  double seed_ms = 0;    ///< of which the first incumbents (seeding), ms
  std::vector<model::XcSearchNode> trace_nodes;     ///< sampled (option trace)
  std::vector<model::XcBoundSample> bound_history;  ///< sampled (option trace)
};

/** Track queries answered from the box tree (furthest points, closest closing pairs), memoised;
 *  exposed so tests can check them against brute force. */
class TreeQueries;

/** Solves one track under one rule set. */
class Solver {
 public:
  /** Prepares the tree and the per-fix furthest-distance bounds for `track`. */
  Solver(std::vector<geo::LatLon> track, const RuleSet& rules);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /** Runs the search. */
  SolverResult solve(const SolverOptions& options);
  /** The queries the scores were computed with (for tests and for re-scoring). */
  TrackQueries& queries() noexcept;
  /** The box tree (for the search trace). */
  const BoxTree& tree() const noexcept;

 private:
  std::unique_ptr<TreeQueries> q_;
  const RuleSet& rules_;
};

}  // namespace optiline::xc
