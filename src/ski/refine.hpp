#pragma once
/** What `refinement.converged` claims (src/ski/README.md §Honest convergence), apart from the
 *  solve so that its rules are tested one by one. */
#include <optional>
#include <string>

#include "model/ski_result.hpp"
#include "ski/dp.hpp"
#include "ski/optimizer.hpp"

namespace optiline::ski {

/** Why a refined answer is not converged, "" when it is: refinement ran (`rf.enabled`), the
 *  answer `line` is feasible and stops at no node, it is at most 1% above `search_time_s` (its
 *  own last discrete pass), the band passes met the tolerance (`band_converged`) and `rf.check`,
 *  the finer-mesh check, agreed within ro.check_tolerance. */
std::string not_converged_reason(const model::SkiRefinement& rf, const DpSolution& line,
                                 std::optional<double> search_time_s, bool band_converged,
                                 const RefineOptions& ro);

}  // namespace optiline::ski
