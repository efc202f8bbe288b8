#pragma once
/** Errors about solve options. The engine names what an option means ("mesh columns"), never a
 *  command-line flag; src/cli maps each SolveOption to its flag. */
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace optiline::ski {

/** The solve options an OptionError can be about. */
enum class SolveOption {
  kBackend,
  kColumns,
  kRowsBetween,
  kConvergence,
  kExact,
  kModel,
  kClVectorWidth,
  kRefinePasses,
  kRefineTolerance,
  kTurnModel,
  kMinRadius,
  kLateralAcceleration,
};

/** What the option means, in words ("mesh columns (nodes per row)"). */
std::string_view option_meaning(SolveOption option);

/** A bad solve option: an InputError located at the option's meaning. */
using OptionError = core::OptionError<SolveOption>;

}  // namespace optiline::ski
