#pragma once
/** The CLI's call into the ski optimiser facade: maps the engine's option errors (which name
 *  what an option means) to the command-line flags that set them. */
#include "model/ski_result.hpp"
#include "ski/optimizer.hpp"

namespace optiline::cli {

/** ski::solve_course, rethrowing a ski::OptionError as a core::InputError at its flag. */
model::SkiResult solve_ski(const ski::Course& course, const ski::SolveOptions& options);

}  // namespace optiline::cli
