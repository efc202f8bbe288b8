// The run options shared by `optiline ski` and `optiline report`: athletes' runs compared with
// the optimal line (ski/run_analysis.hpp).
#include "cli/command.hpp"
#include "core/errors.hpp"
#include "ski/run_analysis.hpp"

namespace optiline::cli {

void add_run_options(CLI::App& app, std::vector<std::string>& runs,
                     std::vector<std::string>& athletes, bool& fit_skier) {
  app.add_option("--run", runs,
                 "an athlete's run to compare with the optimal line: GPX 1.1 with times (the "
                 "course needs \"geo\") or CSV t_s,x_m,y_m in course coordinates; repeatable");
  app.add_option("--athlete", athletes,
                 "athlete of each --run, in the same order (default: the file's author)");
  app.add_flag("--fit-skier", fit_skier,
               "fit friction mu and drag k to each run's speed and solve the optimal line for "
               "that skier");
}

void attach_runs(const ski::Course& course, model::SkiResult& result,
                 const ski::SolveOptions& solve, const std::vector<std::string>& runs,
                 const std::vector<std::string>& athletes, bool fit_skier) {
  if (runs.empty() && (!athletes.empty() || fit_skier)) {
    throw core::InputError(athletes.empty() ? "--fit-skier" : "--athlete",
                           "needs at least one --run");
  }
  if (athletes.size() > runs.size()) {
    throw core::InputError("--athlete", "more athletes (" + std::to_string(athletes.size()) +
                                            ") than runs (" + std::to_string(runs.size()) + ")");
  }
  std::vector<ski::RunInput> inputs;
  for (std::size_t i = 0; i < runs.size(); ++i)
    inputs.push_back({runs[i], i < athletes.size() ? athletes[i] : std::string()});
  ski::RunOptions o;
  o.fit_skier = fit_skier;
  o.solve = solve;
  ski::add_runs(course, result, inputs, o);
}

}  // namespace optiline::cli
