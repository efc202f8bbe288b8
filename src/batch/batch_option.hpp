#pragma once
/** Errors about batch settings. Batch names what a setting means ("course sweep"), never a
 *  command-line flag; src/cli maps each BatchOption to its flag. */
#include <string_view>

#include "core/errors.hpp"

namespace optiline::batch {

/** The batch settings an OptionError can be about. */
enum class BatchOption { kSweep };

/** What the setting means, in words. */
constexpr std::string_view option_meaning(BatchOption option) {
  switch (option) {
    case BatchOption::kSweep:
      return "course sweep";
  }
  return "setting";
}

/** A bad batch setting: an InputError located at the setting's meaning. */
using OptionError = core::OptionError<BatchOption>;

}  // namespace optiline::batch
