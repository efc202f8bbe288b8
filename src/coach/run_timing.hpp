#pragma once
/** Official times of athletes' runs from a timing system (--timing FILE.csv), which anchor the
 *  runs' timing (README.md §Timing anchors). The table has the header
 *  `run,start_utc,finish_utc` with optional further columns `split_N_utc` (gate N), one row per
 *  run; a time is an XML Schema dateTime (as GPX writes them: GPX runs) or a number of seconds on
 *  the run file's own clock (CSV runs' t_s). */
#include <optional>
#include <string>
#include <vector>

namespace optiline::coach {

/** One run's official times on its file's clock (RunTrack::t0_s), s. */
struct RunAnchors {
  std::string where;  ///< "file:line" of the row
  double start_s = 0, finish_s = 0;
  std::vector<std::optional<double>> split_s;  ///< per gate, index gate - 1 (absent: no split)
};

/** One row of the table: the run it names and its times. */
struct TimingRow {
  std::string run;
  RunAnchors anchors;
};

/** Reads a timing table from CSV rows as parsed (rows[0] the header). Throws core::InputError
 *  at "source:line" for a missing or unknown column, a split for a gate the course lacks
 *  (`gates` of them), a row of the wrong width, an empty run name or one given twice, a time
 *  that is not one, or a finish not after the start. */
std::vector<TimingRow> parse_timing(const std::vector<std::vector<std::string>>& rows,
                                    const std::string& source, std::size_t gates);

}  // namespace optiline::coach
