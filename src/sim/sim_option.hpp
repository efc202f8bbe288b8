#pragma once
/** Errors about the simulators' settings. The simulator names what a setting means ("course
 *  size"), never a command-line flag; src/cli maps each SimOption to its flag. */
#include <string_view>

#include "core/errors.hpp"

namespace optiline::sim {

/** The simulated-flight settings an OptionError can be about. */
enum class SimOption { kCourse, kSize, kWind, kLaunch, kLaunchAltitude, kDate };

/** What the setting means, in words ("course size"). */
constexpr std::string_view option_meaning(SimOption option) {
  switch (option) {
    case SimOption::kCourse:
      return "simulated course";
    case SimOption::kSize:
      return "course size";
    case SimOption::kWind:
      return "wind speed";
    case SimOption::kLaunch:
      return "launch position";
    case SimOption::kLaunchAltitude:
      return "launch altitude";
    case SimOption::kDate:
      return "flight date";
  }
  return "setting";
}

/** A bad simulator setting: an InputError located at the setting's meaning. */
using OptionError = core::OptionError<SimOption>;

}  // namespace optiline::sim
