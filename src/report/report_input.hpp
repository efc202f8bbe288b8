#pragma once
/** The inputs of a report: saved results (ski or XC) read from JSON, told apart by `format`.
 *  The report never runs an engine; the CLI solves courses and scores IGC files first. */
#include <string>
#include <variant>
#include <vector>

#include "model/ski_result.hpp"
#include "model/xc_score.hpp"

namespace optiline::report {

/** What an input file holds, from its first bytes and its `format` field. */
enum class InputKind {
  kSkiResult,  ///< "optiline-ski-result/1"
  kXcScore,    ///< "optiline-xc-score/1"
  kCourse,     ///< "optiline-course/1" (to be solved)
  kIgc,        ///< an IGC tracklog (to be scored)
};

/** Where a report entry's result came from (the report header says so). */
enum class EntryOrigin {
  kSavedResult,   ///< read from a result JSON
  kSolvedCourse,  ///< a course file solved for this report
  kScoredIgc,     ///< an IGC file scored for this report
};

/** One result to report, with the file it came from. */
struct ReportEntry {
  std::string source;  ///< input path (or "embedded:NAME")
  std::variant<model::SkiResult, model::XcScore> result;
  EntryOrigin origin = EntryOrigin::kSavedResult;
};

/** Classifies file content: JSON by its `format` field, anything else not starting with '{' as
 *  IGC. Throws core::InputError for JSON with a missing or unknown format. */
InputKind classify_input(const std::string& text, const std::string& source);

/** Parses a result JSON (ski or XC). Throws core::InputError naming the file and line or JSON
 *  pointer when the text is not valid JSON or not a result. */
ReportEntry parse_result(const std::string& text, const std::string& source);

/** Reads and parses a result JSON file. */
ReportEntry read_result(const std::string& path);

}  // namespace optiline::report
