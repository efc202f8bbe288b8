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
  kClPrecision,
  kRefinePasses,
  kRefineTolerance,
  kTurnModel,
  kMinRadius,
  kLateralAcceleration,
};

/** What the option means, in words ("mesh columns (nodes per row)"). */
std::string_view solve_option_meaning(SolveOption option);

/** A bad solve option: an InputError located at the option's meaning. */
class OptionError : public core::InputError {
 public:
  OptionError(SolveOption option, const std::string& message)
      : core::InputError(std::string(solve_option_meaning(option)), message),
        option_(option),
        message_(message) {}
  /** Which option. */
  SolveOption option() const noexcept { return option_; }
  /** The reason, without the location. */
  const std::string& message() const noexcept { return message_; }

 private:
  SolveOption option_;
  std::string message_;
};

}  // namespace optiline::ski
