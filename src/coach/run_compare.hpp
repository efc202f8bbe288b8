#pragma once
/** What coaches compare besides the optimal line (src/coach/README.md §What coaches compare):
 *  runs grouped per athlete, and two chosen runs head to head. */
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "model/ski_result.hpp"

namespace optiline::coach {

/** The runs of `r` per athlete (a run without an athlete stands alone under its label): the
 *  best run (the fastest without a missed gate, else the fastest), the mean time and the spread
 *  (slowest minus fastest). Athletes in order of their best time. */
std::vector<model::SkiAthlete> group_by_athlete(const model::SkiResult& r);

/** The run of `r` that `name` names: its name, its label (model::run_label) or its 1-based
 *  place in runs[]; nullopt when none or several do. */
std::optional<std::size_t> find_run(const model::SkiResult& r, std::string_view name);

/** Run b against run a of `r` (0-based places): b minus a per sector and gate, with standard
 *  errors from both tracks' noise (the runs' errors are independent, so they add in
 *  quadrature). */
model::SkiRunComparison compare_two(const model::SkiResult& r, std::size_t a, std::size_t b);

}  // namespace optiline::coach
