#pragma once
/** `optiline ski COURSE --sweep POINTER=FROM:TO:STEP ...`: the sweep half of the ski command,
 *  kept apart from its solve options (ski_command.cpp). */
#include <string>
#include <vector>

#include "ski/optimizer.hpp"

namespace optiline::cli {

/** What the ski command was asked to sweep and where the results go. */
struct SkiSweepRequest {
  std::string course;              ///< course file or embedded:NAME
  std::vector<std::string> specs;  ///< --sweep arguments
  std::string plate;               ///< --sweep-plate FILE (.png or .svg; empty: none)
  std::string output;              ///< -o: the sweep JSON (empty: none)
  int jobs = 0;                    ///< variants solved at once (0: the cores)
};

/** Solves every variant with `options`, prints the table on stdout, writes the sweep JSON and
 *  plate when asked; returns the exit code. Throws core::InputError for a bad sweep. */
int run_ski_sweep(const SkiSweepRequest& request, const ski::SolveOptions& options);

}  // namespace optiline::cli
