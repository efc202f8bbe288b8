#pragma once
/** Continuous polish of a line after the discrete search (paper section 4.3, "global + local";
 *  SKI.md section 9): the x of every node inside its row's interval is optimised with NLopt's
 *  SLSQP. Eq. 29 jumps from 1 to upper^power at cos(delta) = upper, so each node keeps the turn
 *  regime it has in the starting line (free, penalised or stopped) as a constraint with a
 *  margin, inside which the turn factor is smooth; a second run with a tiny margin follows, and
 *  the result is always the true model's re-simulation, kept only when it is faster. */
#include <cstdint>
#include <vector>

#include "ski/dp.hpp"
#include "ski/mesh.hpp"

namespace optiline::ski {

/** The polished line. */
struct PolishResult {
  std::vector<double> x_m;       ///< node x per row (the starting line's when not improved), m
  DpSolution line;               ///< true-model re-simulation of x_m
  std::int64_t simulations = 0;  ///< segment simulations the polish ran
  bool improved = false;         ///< the polished line is faster than the starting line
};

/** Polishes the line through `x0_m` (one x per row of `mesh`, whose rows give y and the
 *  interval each node may move in). `start` is the true-model time of x0 (its re-simulation). */
PolishResult polish_line(const Mesh& mesh, const std::vector<double>& x0_m,
                         const DpOptions& options, const DpSolution& start);

}  // namespace optiline::ski
