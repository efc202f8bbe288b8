// The CLI's flags for the ski engine's solve options (ski_solve.hpp).
#include "cli/ski_solve.hpp"

#include "ski/solve_option.hpp"

namespace optiline::cli {
namespace {

const char* flag(ski::SolveOption option) {
  switch (option) {
    case ski::SolveOption::kBackend:
      return "--backend";
    case ski::SolveOption::kColumns:
      return "--columns";
    case ski::SolveOption::kRowsBetween:
      return "--rows-between";
    case ski::SolveOption::kConvergence:
      return "--convergence";
    case ski::SolveOption::kExact:
      return "--exact";
    case ski::SolveOption::kModel:
      return "--model";
    case ski::SolveOption::kClVectorWidth:
      return "--cl-vector-width";
    case ski::SolveOption::kClPrecision:
      return "--cl-precision";
    case ski::SolveOption::kRefinePasses:
      return "--refine-passes";
    case ski::SolveOption::kRefineTolerance:
      return "--refine-tol";
    case ski::SolveOption::kTurnModel:
      return "--turn-model";
    case ski::SolveOption::kMinRadius:
      return "--min-radius";
    case ski::SolveOption::kLateralAcceleration:
      return "--max-lateral-g";
  }
  return "option";
}

}  // namespace

model::SkiResult solve_ski(const ski::Course& course, const ski::SolveOptions& options) {
  try {
    return ski::solve_course(course, options);
  } catch (const ski::OptionError& e) {
    throw core::InputError(flag(e.option()), e.message());
  }
}

}  // namespace optiline::cli
