// The CLI's call into the ski optimiser facade (ski_solve.hpp).
#include "cli/ski_solve.hpp"

#include "cli/option_flags.hpp"

namespace optiline::cli {

model::SkiResult solve_ski(const ski::Course& course, const ski::SolveOptions& options) {
  return at_flags([&] { return ski::solve_course(course, options); });
}

}  // namespace optiline::cli
