#pragma once
/** The ski-line optimiser facade: course -> mesh -> DP (serial or OpenCL) -> model::SkiResult.
 *  The CLI, `optiline report` and `optiline demo` call only this. */
#include <optional>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "ski/course.hpp"
#include "ski/dp_opencl.hpp"

namespace optiline::ski {

/** How to solve a course; unset optionals take the course file's values. */
struct SolveOptions {
  std::optional<int> columns;             ///< nodes per row (>= 2)
  std::optional<int> rows_between;        ///< rows between key rows (>= 0)
  bool no_elimination = false;            ///< main answer without the turn penalty
  bool exact = false;                     ///< Pareto-label exact mode
  std::optional<SegmentModelKind> model;  ///< segment model (default: the course's)
  std::string backend = "auto";           ///< serial | opencl | auto
  OpenClOptions opencl;
  std::vector<int> convergence;  ///< column counts to solve for the convergence table
  bool progress = true;          ///< progress on stderr when it is a terminal
};

/** Solves `course`: the main line and the no-elimination line (always), plus the convergence
 *  sequence. backend "opencl" propagates core::DeviceError; "auto" falls back to serial with one
 *  core::warn line and records the reason. Throws core::InputError for bad options. No feasible
 *  line is not an error: time_s is left empty. */
model::SkiResult solve_course(const Course& course, const SolveOptions& options);

}  // namespace optiline::ski
