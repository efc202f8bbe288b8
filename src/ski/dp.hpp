#pragma once
/** Dynamic programming over the mesh (src/ski/README.md §Dynamic programming; paper Algorithms
 *  1-4).
 *
 *  State: an edge (r, i, j) from node i of row r to node j of row r+1 holds the best arrival
 *  time T at node j, the exit speed V and the predecessor edge (r-1, k, i).
 *
 *  RELAXATION ORDER AND TIE-BREAKS (every backend must reproduce these exactly):
 *  - Geometry of an edge from (x0, y0) to (x1, y1): dx = x1 - x0, dy = y1 - y0,
 *    l = sqrt(dx*dx + dy*dy), unit vector (ux, uy) = (dx / l, dy / l), cos_beta = uy,
 *    a = g_sin_alpha * uy - g_mu_cos_alpha with g_sin_alpha = g * sin(alpha) and
 *    g_mu_cos_alpha = g * mu * cos(alpha) computed once. Segment times: ClosedSegment::make then
 *    evaluate (closed_form.hpp), exactly that sequence of operations.
 *  - Row 0 edges (0, 0, j): from rest, T = t, V = v1 (infeasible: T = +inf).
 *  - Row r >= 1, edge (r, i, j): predecessors k = 0, 1, ..., n(r-1)-1 in ascending order; a
 *    predecessor with T = +inf is skipped. cos_delta = uxp * ux + uyp * uy (unit vectors of the
 *    predecessor edge p and this edge); f = 1 if no_elimination or cos_delta >= upper,
 *    cos_delta^power if lower < cos_delta < upper (integer powers 1..8 by repeated
 *    multiplication r = c; r *= c ..., others by pow), else 0; v0 = (carry * V_k) * f. The
 * candidate T_k + t(v0) replaces the incumbent only if it is STRICTLY smaller, so ties go to the
 * lowest k. An infeasible simulation is no candidate. No candidate: T = +inf.
 *  Under the radius turn model v0 = RadiusRule::entry_speed (turn_model.hpp) of the
 *  predecessor's start node k (row r-1), node i and node j, in place of (carry * V_k) * f.
 *  - Answer: the last row's edge with the least T, scanning i ascending then j ascending, strict
 *    less-than (ties: lowest (i, j)); traced back through the predecessors.
 *  - Eq. 30 dominance is used only where it is exact: every predecessor whose turn factor is 0
 *    enters with v0 = 0 and so has the same segment time; only the first with the least T among
 *    them can win. The black-box (numeric) loop therefore simulates that rest segment once per
 *    edge; the closed-form loop evaluates it per predecessor (bit-identical, cheaper than a
 *    branch), and exact mode keeps only the fastest label of such a predecessor edge.
 *  - simulations counts the segment evaluations run: every (predecessor with finite T, edge) pair
 *    in the closed-form loop, one rest segment per edge for the turn-factor-0 group otherwise.
 *  Values are kept for two rows only (Theta(C^2)); back-pointers for all rows (Theta(R C^2)).
 *
 *  Exact mode keeps, per edge, the Pareto set of labels (T, V) (no label with T' <= T and
 *  V' >= V, one of them strict). Because a larger entry speed never makes a segment slower or
 *  its exit slower (the ODE's solutions do not cross), and the turn factor depends on the edges
 *  only, a dominated label can never lead to a faster line: exact mode is optimal on the mesh. */
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "ski/course.hpp"
#include "ski/limits.hpp"
#include "ski/mesh.hpp"
#include "ski/segment_model.hpp"
#include "ski/skier_physics.hpp"

namespace optiline::ski {

/** What the DP optimises and how. */
struct DpOptions {
  double slope_deg = 15;  ///< alpha, degrees
  Skier skier;
  TurnPenalty penalty;
  TurnModel turn;               ///< eq. 29 (with `penalty`) or the radius rule (turn_model.hpp)
  bool no_elimination = false;  ///< f = 1 always (chain of brachistochrones lower bound)
  bool exact = false;           ///< Pareto labels (T, V) per edge instead of min-T per edge
  std::int64_t max_labels = kMaxExactLabels;  ///< exact mode stops past this many labels
  SegmentModelKind model = SegmentModelKind::kClosed;
  double numeric_rel_tol = 1e-13;  ///< tolerance of the numeric model
  /** The ground of a terrain course (surface.hpp): every segment's grade, friction normal and
   *  turn come from it (src/ski/README.md §Terrain); null on a plane course. */
  std::shared_ptr<const Surface> surface;
  /** Called after each row with (rows done, rows total); may be empty. */
  std::function<void(int, int)> progress;
};

/** The engine's options for `course` as its file gives them: slope, ground, skier, eq. 29's
 *  parameters, turn model and segment model; the rest (no elimination, exact mode, ...) at their
 *  defaults. The solver, the coach's re-timing of runs and the tests start from this. */
DpOptions course_dp_options(const Course& course);

/** The optimal line found (or none). Per-row vectors have one entry per mesh row. */
struct DpSolution {
  bool feasible = false;
  double time_s = 0;              ///< total time, s (meaningless when !feasible)
  std::vector<int> nodes;         ///< node index in each row
  std::vector<double> t_s;        ///< arrival time at each row's node, s (0 at the start)
  std::vector<double> v_in_mps;   ///< speed arriving at the node, m/s (0 at the start)
  std::vector<double> v_out_mps;  ///< speed leaving it after the turn penalty (= v_in at finish)
  std::int64_t simulations = 0;   ///< segment simulations run
  std::int64_t labels = 0;        ///< exact mode: labels created (0 otherwise)
  std::int64_t max_labels_per_edge = 0;  ///< exact mode: largest Pareto set seen
};

/** Runs the serial DP (exact mode when options.exact). */
DpSolution solve_dp_serial(const Mesh& mesh, const DpOptions& options);

/** Times a given line (node index per row) with the same rules as the DP: the re-simulation
 *  oracle. Infeasible lines give feasible = false. */
DpSolution simulate_line(const Mesh& mesh, const DpOptions& options, const std::vector<int>& nodes);

/** Per-node turn factor override for simulate_path: (row, cos delta) -> f. */
using TurnFactorFn = std::function<double(int, double)>;

/** Times the polyline through (x_m[r], y_m[r]), one point per row, with the same operations as
 *  the DP (simulate_line is this on a mesh's nodes). `factor`, when given, replaces eq. 29 at
 *  every node (the polish's smooth surrogate); the reported time is otherwise the true model's. */
DpSolution simulate_path(const std::vector<double>& x_m, const std::vector<double>& y_m,
                         const DpOptions& options, const TurnFactorFn* factor = nullptr);

/** A path simulation's state on arriving at a row: elapsed time, arrival speed and the unit
 *  direction of the segment that arrived (unused at row 0). */
struct PathState {
  double t_s = 0, v_in_mps = 0, ux = 0, uy = 0;
  double x_from_m = 0, y_from_m = 0;  ///< where the arriving segment started (the radius rule)
  double uz = 0, z_from_m = 0;  ///< terrain: the direction's z and the start's height (else 0)
};

/** The constants a path simulation needs of its options (the segment ODE's, the radius and
 *  carve rules'), made once: simulate_path_from called per node by the polish's gradient would
 *  otherwise rebuild them (a sin and two cos) on every call. */
struct PathRules {
  SkierPhysics physics;
  RadiusRule radius;
  CarveRule carve;
  /** The constants of `options`. */
  static PathRules make(const DpOptions& options) noexcept;
};

/** Continues the simulation of the polyline through (x_m[r], y_m[r]) from row `from`, arriving
 *  in `state`, to the last row, with simulate_path's operations; `states` (rows entries, may be
 *  null) receives the state at each later row. Returns the total time (+inf when the skier
 *  stops); `simulations` counts the segments run. The polish's lean objective. */
double simulate_path_from(const double* x_m, const double* y_m, int rows, int from, PathState state,
                          const DpOptions& options, const TurnFactorFn* factor, PathState* states,
                          std::int64_t& simulations);
/** The same with the constants of `options` already made (`rules`). */
double simulate_path_from(const PathRules& rules, const double* x_m, const double* y_m, int rows,
                          int from, PathState state, const DpOptions& options,
                          const TurnFactorFn* factor, PathState* states, std::int64_t& simulations);

/** One straight segment of a path on a plane course under the closed form, from (x0, y0) to
 *  (x1, y1): its direction and its closed-form constants, which do not depend on the speed.
 *  The polish keeps one per segment of its line, so that a node moved by a finite difference
 *  re-makes only the two segments that touch it. */
struct PathSegment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< ends, m
  double ux = 0, uy = 0;                  ///< unit direction
  ClosedSegment closed;                   ///< the segment's closed-form constants
};

/** The segment from (x0, y0) to (x1, y1) with simulate_path's operations. */
PathSegment path_segment(const PathRules& rules, double x0, double y0, double x1,
                         double y1) noexcept;

/** One step of simulate_path_from on a plane course under the closed form (the same operations,
 *  so the same bits): the turn at row `e` (none at row 0) entered in `state`, then `segment`
 *  from row e to e + 1; `state` becomes the state at row e + 1. False when the skier stops
 *  (state then unchanged). */
bool path_step_plane(const PathRules& rules, const DpOptions& options, const TurnFactorFn* factor,
                     int e, const PathSegment& segment, PathState& state) noexcept;

/** Turn factor f(cos delta) of paper eq. 29 (1 when no_elimination). */
double turn_factor(const TurnPenalty& penalty, bool no_elimination, double cos_delta) noexcept;

}  // namespace optiline::ski
