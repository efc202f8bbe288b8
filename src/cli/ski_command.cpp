// `optiline ski COURSE.json`: the minimum-time line through a course of gates (src/ski/README.md).
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/ski_solve.hpp"
#include "cli/ski_sweep.hpp"
#include "coach/run_analysis.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"

namespace optiline::cli {
namespace {

struct SkiArgs {
  std::string course;
  int columns = 0;
  int rows_between = -1;
  bool no_elimination = false;
  bool exact = false;
  std::string model;
  std::string backend = "auto";
  std::string cl_device;
  std::string cl_precision = "double";
  std::string output;
  std::vector<int> convergence;
  SkiSweepRequest sweep;
  bool no_refine = false;
  bool no_polish = false;
  bool no_polish_rows = false;
  int refine_passes = ski::RefineOptions{}.max_passes;
  double refine_tol = ski::RefineOptions{}.tolerance;
  RunArgs runs;
  TurnArgs turn;
};

CommandRun configure_ski(CLI::App& app) {
  auto args = std::make_shared<SkiArgs>();
  app.add_option("COURSE", args->course, "course file (optiline-course/1), or embedded:NAME")
      ->required();
  CLI::Option* columns = app.add_option(
      "--columns", args->columns, "nodes per gate/between/finish row (default: the course's)");
  CLI::Option* rows_between =
      app.add_option("--rows-between", args->rows_between,
                     "rows between consecutive key rows (default: the course's)");
  app.add_flag("--no-elimination", args->no_elimination,
               "solve the main line without the turn penalty");
  app.add_flag("--exact", args->exact, "exact mode: Pareto labels (T, V) per edge");
  app.add_option("--model", args->model, "segment model: closed | numeric (default: the course's)");
  app.add_option("--backend", args->backend, "serial | opencl | auto")->default_str("auto");
  app.add_option("--cl-device", args->cl_device, "OpenCL device name substring");
  app.add_option("--cl-precision", args->cl_precision,
                 "OpenCL kernel arithmetic: double (same line as serial) | float (faster; the "
                 "line is re-timed in double)")
      ->default_str("double");
  app.add_option("--convergence", args->convergence,
                 "also solve these column counts, e.g. 8,16,32,64")
      ->delimiter(',');
  app.add_flag("--no-refine", args->no_refine,
               "no band refinement and no polish: the paper's single mesh");
  app.add_flag("--no-polish", args->no_polish, "no continuous polish after the discrete search");
  app.add_flag("--no-polish-rows", args->no_polish_rows,
               "the polish moves node x only, not the y of rows between key rows");
  app.add_option("--refine-passes", args->refine_passes, "band-refinement pass limit")
      ->default_str(std::to_string(ski::RefineOptions{}.max_passes));
  app.add_option("--refine-tol", args->refine_tol,
                 "stop refining when a pass lowers the time by at most this relative change")
      ->default_str("1e-04");
  add_run_options(app, args->runs);
  add_turn_options(app, args->turn);
  app.add_option("-o,--output", args->output, "result JSON (default: standard output)");
  app.add_option("--sweep", args->sweep.specs,
                 "solve the course with a field varied, POINTER=FROM:TO:STEP (JSON pointer into "
                 "the course, e.g. gates/3/x=-2:2:0.5; repeat for a grid): prints a table, -o "
                 "writes the sweep JSON");
  app.add_option("--sweep-plate", args->sweep.plate,
                 "with --sweep: plate of time and max speed against the swept value (.png|.svg)");
  app.add_option("--sweep-jobs", args->sweep.jobs,
                 "with --sweep: variants solved at once (default: the cores)")
      ->check(CLI::PositiveNumber);
  return [args, columns, rows_between]() {
    const ski::Course course = ski::load_course(args->course);
    ski::SolveOptions o;
    if (*columns) o.columns = args->columns;
    if (*rows_between) o.rows_between = args->rows_between;
    o.no_elimination = args->no_elimination;
    o.exact = args->exact;
    if (!args->model.empty()) o.model = enum_flag<ski::SegmentModelKind>("--model", args->model);
    apply_turn_options(args->turn, o);
    o.backend = enum_flag<model::Backend>("--backend", args->backend);
    o.opencl.device_filter = args->cl_device;
    o.opencl.precision = enum_flag<model::KernelPrecision>("--cl-precision", args->cl_precision);
    o.convergence = args->convergence;
    o.refine.enabled = !args->no_refine;
    o.refine.polish = !args->no_refine && !args->no_polish;
    o.refine.polish_rows = !args->no_polish_rows;
    o.refine.max_passes = args->refine_passes;
    o.refine.tolerance = args->refine_tol;
    if (!args->sweep.specs.empty()) {
      args->sweep.course = args->course;
      args->sweep.output = args->output;
      return run_ski_sweep(args->sweep, o);
    }
    model::SkiResult res = solve_ski(course, o);
    if (!res.time_s) {
      std::fprintf(stderr,
                   "optiline: no feasible line through \"%s\" on a %d-column mesh: the skier stops "
                   "before the finish on every line (time_s is null)\n",
                   course.name.c_str(), res.mesh.columns);
    }
    if (res.refinement.escalations) {
      // Each escalation: the finer mesh disagreed, so its answer became the answer.
      for (const model::SkiConvergenceCheck& e : *res.refinement.escalations) {
        const double fine = e.fine_time_s.value_or(0);
        std::fprintf(stderr,
                     "optiline: %s: escalated: rows_between %d, %d columns gave %s s, a finer "
                     "mesh (rows_between %d, %d columns) %s s (%s%% apart): its answer is the "
                     "answer\n",
                     course.name.c_str(), e.rows_between, e.columns,
                     core::format_fixed(e.time_s.value_or(0), 5).c_str(), e.fine_rows_between,
                     e.fine_columns, core::format_fixed(fine, 5).c_str(),
                     core::format_fixed(100 * e.error_estimate_s.value_or(0) / fine, 3).c_str());
      }
    }
    if (res.time_s && res.refinement.enabled && !res.refinement.converged) {
      // The answer is not the course's (only this mesh's): say so where the user looks.
      std::fprintf(stderr, "optiline: %s: not converged: %s\n", course.name.c_str(),
                   res.refinement.not_converged.c_str());
    }
    const RunArgs& r = args->runs;
    if (!r.runs.empty() || !r.athletes.empty() || r.fit_skier || !r.timing.empty() ||
        !r.compare.empty())
      attach_runs(course, res, o, r);
    write_output(args->output, nlohmann::json(res).dump(1) + "\n");
    // The athletes' summary goes where the JSON does not: stdout when it went to a file.
    print_athletes(res, args->output.empty() || args->output == "-" ? stderr : stdout);
    return 0;
  };
}

const int registered_ski = register_command(
    {"ski", "minimum-time line of a ski racer through a course of gates", configure_ski, 10});

}  // namespace
}  // namespace optiline::cli
