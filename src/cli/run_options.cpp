// The run options shared by `optiline ski` and `optiline report`: athletes' runs compared with
// the optimal line (ski/run_analysis.hpp), timed from a timing system's CSV where given
// (ski/run_timing.hpp; the CSV split by libcsv as batch manifests are).
#include "batch/batch_input.hpp"
#include "cli/command.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "ski/run_analysis.hpp"

namespace optiline::cli {
namespace {

/** Largest timing file read, bytes. */
constexpr std::size_t kMaxTimingBytes = 16u << 20;

}  // namespace

void add_run_options(CLI::App& app, RunArgs& args) {
  app.add_option("--run", args.runs,
                 "an athlete's run to compare with the optimal line: GPX 1.1 with times (the "
                 "course needs \"geo\") or CSV t_s,x_m,y_m in course coordinates; repeatable");
  app.add_option("--athlete", args.athletes,
                 "athlete of each --run, in the same order (default: the file's author)");
  app.add_flag("--fit-skier", args.fit_skier,
               "fit friction mu and drag k to each run's speed and solve the optimal line for "
               "that skier");
  app.add_option("--timing", args.timing,
                 "the timing system's official times: CSV run,start_utc,finish_utc[,split_N_utc"
                 "...], one row per run (named by its GPX track name, else its file name)");
}

void check_run_args(const RunArgs& args) {
  if (args.runs.empty() && (!args.athletes.empty() || args.fit_skier || !args.timing.empty())) {
    throw core::InputError(!args.timing.empty() ? "--timing"
                           : args.fit_skier     ? "--fit-skier"
                                                : "--athlete",
                           "needs at least one --run");
  }
  if (args.athletes.size() > args.runs.size()) {
    throw core::InputError("--athlete", "more athletes (" + std::to_string(args.athletes.size()) +
                                            ") than runs (" + std::to_string(args.runs.size()) +
                                            ")");
  }
}

void attach_runs(const ski::Course& course, model::SkiResult& result,
                 const ski::SolveOptions& solve, const RunArgs& args) {
  check_run_args(args);
  std::vector<ski::RunInput> inputs;
  for (std::size_t i = 0; i < args.runs.size(); ++i)
    inputs.push_back({args.runs[i], i < args.athletes.size() ? args.athletes[i] : std::string()});
  ski::RunOptions o;
  o.fit_skier = args.fit_skier;
  o.solve = solve;
  if (!args.timing.empty()) {
    o.timing = ski::parse_timing(
        batch::parse_csv(core::read_file(args.timing, kMaxTimingBytes), args.timing), args.timing,
        course.gates.size());
  }
  ski::add_runs(course, result, inputs, o);
}

}  // namespace optiline::cli
