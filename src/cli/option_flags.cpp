// The flags of the engine options (option_flags.hpp).
#include "cli/option_flags.hpp"

namespace optiline::cli {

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

const char* flag(xc::ScoreOption option) {
  switch (option) {
    case xc::ScoreOption::kRules:
      return "--rules";
    case xc::ScoreOption::kFlight:
      return "--flight";
  }
  return "option";
}

const char* flag(sim::SimOption option) {
  switch (option) {
    case sim::SimOption::kCourse:
      return "--course";
    case sim::SimOption::kSize:
      return "--size-km";
    case sim::SimOption::kWind:
      return "--wind-mps";
    case sim::SimOption::kLaunch:
      return "--start-lat/--start-lon";
    case sim::SimOption::kLaunchAltitude:
      return "--launch-alt";
    case sim::SimOption::kDate:
      return "--date";
  }
  return "option";
}

const char* flag(batch::BatchOption option) {
  switch (option) {
    case batch::BatchOption::kSweep:
      return "--sweep";
  }
  return "option";
}

}  // namespace optiline::cli
