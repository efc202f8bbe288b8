// `optiline simulate-run COURSE`: a seeded, simulated athlete's run near the optimal line, as
// GPX (or CSV), for examples and tests (sim/run_simulator.hpp). The file says it is simulated.
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/errors.hpp"
#include "sim/run_simulator.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"

namespace optiline::cli {
namespace {

struct SimRunArgs {
  std::string course;
  std::string output;
  std::string format;
  sim::RunSimConfig config;
  double mu = -1, k = -1;
};

CommandRun configure_simulate_run(CLI::App& app) {
  auto a = std::make_shared<SimRunArgs>();
  app.add_option("COURSE", a->course, "course file (optiline-course/1), or embedded:NAME")
      ->required();
  app.add_option("--seed", a->config.seed, "random seed (same seed, same file)")->default_str("1");
  app.add_option("--error", a->config.line_error_m,
                 "typical distance of the athlete's line from the optimal line at the gates, m")
      ->default_str("0.7");
  app.add_option("--rate", a->config.rate_hz, "fixes per second, 1 to 20")->default_str("10");
  app.add_option("--noise", a->config.noise_m, "GNSS noise, standard deviation per axis, m")
      ->default_str("0.3");
  app.add_option("--execution", a->config.execution,
                 "how much slower than the model the athlete skis their line (0.02 = 2%)")
      ->default_str("0.02");
  app.add_option("--slow-sector", a->config.slow_sector,
                 "sector (1 = start to gate 1) in which the athlete loses --slow-s seconds");
  app.add_option("--slow-s", a->config.slow_s, "time lost in --slow-sector, s");
  app.add_option("--miss-gate", a->config.miss_gate, "gate passed on the wrong side (1-based)");
  app.add_option("--mu", a->mu, "the athlete's friction (default: the course's)");
  app.add_option("--k", a->k, "the athlete's drag over mass, 1/m (default: the course's)");
  app.add_option("--athlete", a->config.athlete, "athlete name written into the file")
      ->default_str("Simulated athlete");
  app.add_option("--name", a->config.name, "run name (default: \"simulated run, seed N\")");
  app.add_option("--format", a->format,
                 "gpx | csv (default: from the -o extension; gpx needs the course's geo frame)");
  app.add_option("-o,--output", a->output, "output file (default: standard output)");
  return [a]() {
    const ski::Course course = ski::load_course(a->course);
    if (a->mu >= 0) a->config.mu = a->mu;
    if (a->k >= 0) a->config.k = a->k;
    std::string format = a->format;
    if (format.empty()) {
      const auto& o = a->output;
      format = o.size() > 4 && o.substr(o.size() - 4) == ".csv" ? "csv" : "gpx";
    }
    if (format != "gpx" && format != "csv")
      throw core::InputError("--format", "expected gpx or csv, got \"" + format + "\"");
    ski::SolveOptions so;
    so.progress = false;
    const model::SkiResult optimal = ski::solve_course(course, so);
    const coach::RunTrack run = sim::simulate_run(course, optimal, a->config);
    write_output(a->output, format == "gpx" ? sim::run_gpx(course, run, a->config)
                                            : sim::run_csv(run, a->config));
    return 0;
  };
}

const int registered_simulate_run = register_command(
    {"simulate-run", "write a seeded simulated athlete's run (GPX or CSV) near the optimal line",
     configure_simulate_run, 85});

}  // namespace
}  // namespace optiline::cli
