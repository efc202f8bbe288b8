#pragma once
/** What `refinement.converged` claims (src/ski/README.md §Honest convergence), apart from the
 *  solve so that its rules are tested one by one. */
#include <optional>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "ski/dp.hpp"
#include "ski/optimizer.hpp"

namespace optiline::ski {

/** A line handed from one set of rows to another (src/ski/README.md §Robust search). */
struct LineOnRows {
  std::vector<double> x_m;               ///< node x per row of the new rows
  DpSolution line;                       ///< its time there (feasible false: neither candidate is)
  std::optional<double> carried_time_s;  ///< the same polyline re-sampled there, timed there
};

/** The line through `x_m` (one x per row of `from`, timed as `line`) onto the rows of `to` (the
 *  same key rows): the same polyline re-sampled there (x linear in y between its rows) or the
 *  natural spline through its nodes, whichever `d` times faster there. The solver's transfer
 *  onto the answer's rows, the course's rows and the finer-mesh check's rows. */
LineOnRows line_onto_rows(const Mesh& from, const std::vector<double>& x_m, const DpSolution& line,
                          const Mesh& to, const DpOptions& d);

/** Why a refined answer is not converged, "" when it is: refinement ran (`rf.enabled`), the
 *  answer `line` is feasible and stops at no node, it is at most 1% above `search_time_s` (its
 *  own last discrete pass), the band passes met the tolerance (`band_converged`) and `rf.check`,
 *  the finer-mesh check, agreed within ro.check_tolerance. `undone`: the check of an escalation
 *  that was undone because it disagreed by more still (named in the reason). */
std::string not_converged_reason(const model::SkiRefinement& rf, const DpSolution& line,
                                 std::optional<double> search_time_s, bool band_converged,
                                 const RefineOptions& ro,
                                 const model::SkiConvergenceCheck* undone = nullptr);

}  // namespace optiline::ski
