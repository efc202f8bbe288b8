#pragma once
/** The report's gate splits of a ski result as text, for the HTML section and the PDF alike. */
#include "model/ski_result.hpp"
#include "report/text_table.hpp"

namespace optiline::report {

/** One row per gate (gate, pass, pole (x, y), elapsed, sector, speed, the ideal line's time
 *  there and the time lost to it), then, when the line is feasible, the finish row. */
TextTable ski_splits_table(const model::SkiResult& r);

}  // namespace optiline::report
