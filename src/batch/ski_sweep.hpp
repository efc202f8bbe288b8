#pragma once
/** Course sweeps for course setters: a course field (by JSON pointer) varied over a range, each
 *  variant validated and solved, in worker processes (worker_pool.hpp). */
#include <functional>
#include <string>
#include <vector>

#include "model/ski_sweep.hpp"
#include "ski/optimizer.hpp"

namespace optiline::batch {

/** One --sweep argument: POINTER=FROM:TO:STEP. */
struct SweepSpec {
  std::string pointer;  ///< JSON pointer, with its leading '/' ("gates/3/x" -> "/gates/3/x")
  double from = 0, to = 0, step = 0;
};

/** Most variants one sweep may have (all axes together). */
inline constexpr std::size_t kMaxSweepVariants = 100000;

/** Parses "gates/3/x=-2:2:0.5". Throws core::InputError naming `where` (step 0, a step of the
 *  wrong sign, non-numbers, or more than kMaxSweepVariants values). */
SweepSpec parse_sweep(const std::string& text, const std::string& where);

/** FROM, FROM+STEP, ... up to TO (within 1e-9 of a step, so 2 is reached from -2 by 0.5). */
std::vector<double> sweep_values(const SweepSpec& spec);

/** How a variant is solved (the CLI passes its solve, which names flags in option errors). */
using SolveCourse = std::function<model::SkiResult(const ski::Course&)>;

/** Solves every combination of the specs' values (the last varies fastest) of the course file
 *  text `course_json` (named `source`) with `solve`, `jobs` variants at a time. A pointer that
 *  does not name a number in the course is core::InputError; a variant that is not a valid
 *  course (a gate moved out of the corridor) is a variant with its error. */
model::SkiSweep run_sweep(const std::string& course_json, const std::string& source,
                          const std::vector<SweepSpec>& specs, const SolveCourse& solve, int jobs);

/** The sweep as an aligned text table: one column per axis, time (s), max speed (m/s), note. */
std::string sweep_table(const model::SkiSweep& sweep);

}  // namespace optiline::batch
