// Names of the solve options in engine errors (solve_option.hpp).
#include "ski/solve_option.hpp"

namespace optiline::ski {

std::string_view option_meaning(SolveOption option) {
  switch (option) {
    case SolveOption::kBackend:
      return "backend";
    case SolveOption::kColumns:
      return "mesh columns (nodes per row)";
    case SolveOption::kRowsBetween:
      return "rows between key rows";
    case SolveOption::kConvergence:
      return "convergence column counts";
    case SolveOption::kExact:
      return "exact mode (Pareto labels)";
    case SolveOption::kModel:
      return "segment model";
    case SolveOption::kClVectorWidth:
      return "OpenCL vector width";
    case SolveOption::kRefinePasses:
      return "refinement passes";
    case SolveOption::kRefineTolerance:
      return "refinement tolerance";
    case SolveOption::kTurnModel:
      return "turn model";
    case SolveOption::kMinRadius:
      return "minimum turn radius";
    case SolveOption::kLateralAcceleration:
      return "lateral acceleration limit";
  }
  return "option";
}

}  // namespace optiline::ski
