#pragma once
/** The report's view of athletes' runs: the ranking, the gate-by-gate and sector tables in a
 *  coach's words, for templates/ski_section.mustache and the PDF. */
#include <kainjow/mustache.hpp>

#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "report/text_table.hpp"

namespace optiline::report {

/** A template flag: mustache's true or false. */
inline kainjow::mustache::data flag(bool b) {
  using Data = kainjow::mustache::data;
  return Data(b ? Data::type::bool_true : Data::type::bool_false);
}

/** Template data of the runs of `r` ("has_runs", "runs", "ideal", ...), to merge into the ski
 *  section's data. */
void add_run_data(kainjow::mustache::data& section, const model::SkiResult& r);

/** The runs of `r` in ranking order (ties keep the result's order). */
std::vector<const model::SkiRun*> ranked_runs(const model::SkiResult& r);

/** The ranking: one row per run, in ranking order. */
TextTable run_ranking_table(const model::SkiResult& r);

/** One run gate by gate ("G5 missed" where it missed, "G5 uncertain" where the noise cannot tell).
 */
TextTable run_gate_table(const model::SkiRun& run);

/** One run sector by sector. */
TextTable run_sector_table(const model::SkiRun& run);

/** The runs per athlete: best, mean and spread of each athlete's times. */
TextTable athlete_table(const model::SkiResult& r);

/** Two runs head to head (--compare): B minus A per sector and for the whole run, each with its
 *  standard error, and the split into the line and the skiing; empty rows without one. */
TextTable comparison_table(const model::SkiResult& r);

/** The comparison's heading: "B … against A …", or "" without one. */
std::string comparison_title(const model::SkiResult& r);

/** The fitted skier of `run` in words, or "" when it was not fitted. */
std::string run_fit_text(const model::SkiRun& run);

/** What the runs tables mean (the split, the ± and the gate decision), for the HTML and the PDF. */
std::string runs_note(const model::SkiResult& r);

/** The ideal run (best sectors summed) in words, or "" when there is none. */
std::string ideal_run_text(const model::SkiResult& r);

}  // namespace optiline::report
