#pragma once
/** The airspace flags shared by `optiline xc`, `optiline report` and `optiline batch xc`
 *  (--airspace FILE, repeatable; --airspace-classes LIST) and the summary lines of a check. */
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "model/xc_score.hpp"
#include "xc/airspace_check.hpp"

namespace optiline::cli {

/** The airspace flags as parsed. */
struct AirspaceArgs {
  std::vector<std::string> files;  ///< --airspace, in order
  std::string classes;             ///< --airspace-classes, comma-separated
};

/** The OpenAir files read and how to check against them. */
struct LoadedAirspace {
  xc::AirspaceSet set;
  xc::AirspaceCheckOptions options;
  std::string key;  ///< changes when a file's content or the filter changes (batch resume)
};

/** Adds --airspace and --airspace-classes to `app`, bound to `args`. */
void add_airspace_options(CLI::App& app, AirspaceArgs& args);

/** Reads the files of `args` (null when none was given); --airspace-classes without
 *  --airspace is an input error. */
std::shared_ptr<const LoadedAirspace> load_airspace(const AirspaceArgs& args);

/** The terminal summary's airspace lines ("" when the score has no check). */
std::string airspace_summary_text(const model::XcScore& score);

}  // namespace optiline::cli
