#pragma once
/** Continuous polish of a line after the discrete search (paper section 4.3, "global + local";
 *  src/ski/README.md §Refinement and polish): the x of every node inside its row's interval, and
 *  then also the y of the rows between key rows (each inside its own slot, so rows never cross),
 *  are optimised with NLopt's SLSQP. Eq. 29 jumps from 1 to upper^power at cos(delta) = upper, so
 *  each node keeps the turn regime it has in the starting line (free, penalised or stopped) as a
 *  constraint with a margin, inside which the turn factor is smooth; a second run with a tiny
 *  margin follows, and the result is always the true model's re-simulation, kept only when it is
 *  faster. */
#include <cstdint>
#include <vector>

#include "ski/dp.hpp"
#include "ski/mesh.hpp"

namespace optiline::ski {

/** The polished line. */
struct PolishResult {
  std::vector<double> x_m;       ///< node x per row (the starting line's when not improved), m
  std::vector<double> y_m;       ///< node y per row (moved only on between rows), m
  DpSolution line;               ///< true-model re-simulation of (x_m, y_m)
  bool moved_rows = false;       ///< the kept line moved some between row's y
  std::int64_t simulations = 0;  ///< segment simulations the polish ran
  bool improved = false;         ///< the polished line is faster than the starting line
};

/** How much of the carve model's continuation (the surrogate widths 0.3, 0.1, 0.03, 0.01 in
 *  turn) a polish runs. */
enum class Continuation {
  kFull,    ///< every width to convergence (the answer's polish)
  kNarrow,  ///< 0.03 (a few evaluations) and 0.01 only: a start already near its optimum (the
            ///< finer-mesh check's second try; with 120 evaluations for the wide widths the
            ///< answer's polish stopped 0.68% short on random course 2200 at rows_between 8)
  kLast,    ///< 0.01 only, a few evaluations: the polished answer carried onto a finer mesh
            ///< (the finer-mesh check's first try)
};

/** Polishes the line through `x0_m` (one x per row of `mesh`, whose rows give y and the
 *  interval each node may move in). `start` is the true-model time of x0 (its re-simulation).
 *  `move_rows`: after the x polish, polish again with the between rows' y free too, kept only
 *  when faster. The carve model's polish minimises a smooth surrogate of the true model
 *  (CarveRule::turn<true>, kinks rounded, narrowing as `continuation` says) with NLopt's
 *  L-BFGS, each result re-timed with the true model. */
PolishResult polish_line(const Mesh& mesh, const std::vector<double>& x0_m,
                         const DpOptions& options, const DpSolution& start, bool move_rows = true,
                         Continuation continuation = Continuation::kFull);

/** The gradient of the line's time (simulate_path_from from row 0, turn factor `factor` or the
 *  options' model) with respect to x (grad_x) and y (grad_y) of every node, by one backward sweep
 *  of dT/dv (the time still to go as a function of the arrival speed) and central differences
 *  of the three segments a node moves: O(rows) segment simulations, not O(rows^2); `forward`:
 *  forward differences from the line's own states instead, half the simulations (what the
 *  L-BFGS polishes use). Entries of rows 0 and last are computed too. Returns the time, or +inf
 *  (gradients then unset) when the skier stops on the line. */
double path_time_gradient(const std::vector<double>& x_m, const std::vector<double>& y_m,
                          const DpOptions& options, const TurnFactorFn* factor,
                          std::vector<double>& grad_x, std::vector<double>& grad_y,
                          bool forward = false);

}  // namespace optiline::ski
