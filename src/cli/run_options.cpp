// The run options shared by `optiline ski` and `optiline report`: athletes' runs compared with
// the optimal line (coach/run_analysis.hpp), timed from a timing system's CSV where given
// (coach/run_timing.hpp; the CSV split by libcsv as batch manifests are).
#include "batch/batch_input.hpp"
#include "cli/command.hpp"
#include "coach/run_analysis.hpp"
#include "coach/run_compare.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace optiline::cli {
namespace {

/** Largest timing file read, bytes. */
constexpr std::size_t kMaxTimingBytes = 16u << 20;

std::string signed_fixed(double v) {
  const std::string s = core::format_fixed(v, 2);
  return s[0] == '-' ? s : "+" + s;
}

/** The run --compare names, or an error listing the runs. */
std::size_t compared_run(const model::SkiResult& r, const std::string& name) {
  if (const auto i = coach::find_run(r, name)) return *i;
  std::string names;
  for (const auto& run : r.runs) names += (names.empty() ? "" : ", ") + model::run_label(run);
  throw core::InputError("--compare", "no single run named \"" + name + "\" (the runs: " + names +
                                          "; or their places 1 to " +
                                          std::to_string(r.runs.size()) + ")");
}

/** --compare A,B: the comma that splits the value into two runs (names may hold commas). */
void compare_pair(model::SkiResult& r, const std::string& value) {
  for (std::size_t comma = value.find(','); comma != std::string::npos;
       comma = value.find(',', comma + 1)) {
    const auto a = coach::find_run(r, value.substr(0, comma));
    const auto b = coach::find_run(r, value.substr(comma + 1));
    if (a && b) {
      if (*a == *b)
        throw core::InputError("--compare", "\"" + value + "\" names one run twice: give two");
      r.comparison = coach::compare_two(r, *a, *b);
      return;
    }
  }
  const std::size_t comma = value.find(',');
  if (comma == std::string::npos)
    throw core::InputError("--compare", "expected two runs A,B, got \"" + value + "\"");
  compared_run(r, value.substr(0, comma));
  compared_run(r, value.substr(comma + 1));
  throw core::InputError("--compare", "expected two runs A,B, got \"" + value + "\"");
}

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
  app.add_option("--compare", args.compare,
                 "two runs head to head, A,B: run B against run A (each a run's name, its "
                 "\"athlete · name\" label or its place in the --run order, from 1)");
}

void check_run_args(const RunArgs& args) {
  if (args.runs.empty() &&
      (!args.athletes.empty() || args.fit_skier || !args.timing.empty() || !args.compare.empty())) {
    throw core::InputError(!args.compare.empty()  ? "--compare"
                           : !args.timing.empty() ? "--timing"
                           : args.fit_skier       ? "--fit-skier"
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
  std::vector<coach::RunInput> inputs;
  for (std::size_t i = 0; i < args.runs.size(); ++i)
    inputs.push_back({args.runs[i], i < args.athletes.size() ? args.athletes[i] : std::string()});
  coach::RunOptions o;
  o.fit_skier = args.fit_skier;
  o.solve = solve;
  if (!args.timing.empty()) {
    o.timing = coach::parse_timing(
        batch::parse_csv(core::read_file(args.timing, kMaxTimingBytes), args.timing), args.timing,
        course.gates.size());
  }
  coach::add_runs(course, result, inputs, o);
  if (!args.compare.empty()) compare_pair(result, args.compare);
}

void print_athletes(const model::SkiResult& r, std::FILE* out) {
  if (r.athletes.empty()) return;
  std::fprintf(out, "%s: runs per athlete (best, mean, spread = slowest - fastest)\n",
               r.course.name.c_str());
  for (const auto& a : r.athletes) {
    std::fprintf(
        out, "  %-24s %d run%s  best %s s (%s)  mean %s s  spread %s s%s\n", a.athlete.c_str(),
        static_cast<int>(a.runs.size()), a.runs.size() == 1 ? " " : "s",
        core::format_fixed(a.best_s, 2).c_str(), a.best_run.c_str(),
        core::format_fixed(a.mean_s, 2).c_str(), core::format_fixed(a.spread_s, 2).c_str(),
        a.missed ? ("  (" + std::to_string(a.missed) + " with a missed gate)").c_str() : "");
  }
  if (const auto& c = r.comparison) {
    std::fprintf(out, "%s against %s: %s s%s\n", c->b_label.c_str(), c->a_label.c_str(),
                 signed_fixed(c->time_s).c_str(),
                 c->time_sigma_s ? (" ± " + core::format_fixed(*c->time_sigma_s, 2)).c_str() : "");
  }
}

}  // namespace optiline::cli
