#pragma once
/** Errors about scoring options. The XC engine names what an option means ("flight number"),
 *  never a command-line flag; src/cli maps each ScoreOption to its flag. */
#include <string_view>

#include "core/errors.hpp"

namespace optiline::xc {

/** The scoring options an OptionError can be about. */
enum class ScoreOption {
  kRules,   ///< the rule set's name (load_rules)
  kFlight,  ///< which detected flight to score (ScoreOptions::flight)
};

/** What the option means, in words ("flight number"). */
std::string_view option_meaning(ScoreOption option);

/** A bad scoring option: an InputError located at the option's meaning. */
using OptionError = core::OptionError<ScoreOption>;

}  // namespace optiline::xc
