// The ski command's --sweep (ski_sweep.hpp): variants by src/batch, the plate by render/.
#include "cli/ski_sweep.hpp"

#include <thread>

#include "batch/ski_sweep.hpp"
#include "cli/command.hpp"
#include "cli/option_flags.hpp"
#include "cli/ski_solve.hpp"
#include "render/plate.hpp"
#include "render/ski_sweep_plate.hpp"

namespace optiline::cli {

int run_ski_sweep(const SkiSweepRequest& request, const ski::SolveOptions& options) {
  std::vector<batch::SweepSpec> specs;
  for (const std::string& s : request.specs) specs.push_back(batch::parse_sweep(s, "--sweep"));
  const unsigned cores = std::thread::hardware_concurrency();
  const int jobs = request.jobs > 0 ? request.jobs : static_cast<int>(cores == 0 ? 1 : cores);
  ski::SolveOptions o = options;
  o.progress = false;
  const model::SkiSweep sweep = at_flags([&] {
    return batch::run_sweep(
        read_input_text(request.course), request.course, specs,
        [&o](const ski::Course& course) { return solve_ski(course, o); }, jobs);
  });
  if (!request.output.empty()) write_output(request.output, nlohmann::json(sweep).dump(1) + "\n");
  if (!request.plate.empty()) {
    const render::Plate plate = render::ski_sweep_plate(sweep);
    const bool svg =
        request.plate.size() > 4 && request.plate.substr(request.plate.size() - 4) == ".svg";
    write_output(request.plate, svg ? render::render_svg(plate) : render::render_png(plate));
  }
  write_output("", batch::sweep_table(sweep));
  return 0;
}

}  // namespace optiline::cli
