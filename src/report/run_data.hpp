#pragma once
/** The report's view of athletes' runs: the ranking, the gate-by-gate and sector tables in a
 *  coach's words, for templates/ski_section.mustache. */
#include <kainjow/mustache.hpp>

#include "model/ski_result.hpp"

namespace optiline::report {

/** Template data of the runs of `r` ("has_runs", "runs", "ideal", ...), to merge into the ski
 *  section's data. */
void add_run_data(kainjow::mustache::data& section, const model::SkiResult& r);

}  // namespace optiline::report
