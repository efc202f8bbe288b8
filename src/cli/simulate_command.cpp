// `optiline simulate-flight`: writes a seeded, deterministic simulated paraglider flight as IGC
// (sim/flight_simulator.hpp), for examples and tests.
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "cli/command.hpp"
#include "cli/option_flags.hpp"
#include "core/errors.hpp"
#include "sim/flight_simulator.hpp"

namespace optiline::cli {
namespace {

struct SimArgs {
  std::string course = "fai";
  std::string output;
  std::string defects;
  sim::SimConfig config;
  bool quiet = false;
};

sim::SimDefects parse_defects(const std::string& list) {
  sim::SimDefects d;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "dup" || item == "duplicates") {
      d.duplicate_fixes = true;
    } else if (item == "spike") {
      d.spike = true;
    } else if (item == "v" || item == "v-fix") {
      d.v_fix = true;
    } else if (item == "midnight") {
      d.midnight_rollover = true;
    } else if (!item.empty()) {
      throw core::InputError(
          "--defects",
          "unknown defect \"" + item + "\" (expected a comma list of dup, spike, v, midnight)");
    }
  }
  return d;
}

CommandRun configure_simulate(CLI::App& app) {
  auto a = std::make_shared<SimArgs>();
  app.add_option("--course", a->course, "course shape: fai, flat, oar (out-and-return) or free")
      ->default_str("fai");
  app.add_option("--seed", a->config.seed, "random seed (same seed, same file)")->default_str("1");
  app.add_option("--start-lat", a->config.launch.lat_deg, "launch latitude, degrees")
      ->default_str("46");
  app.add_option("--start-lon", a->config.launch.lon_deg, "launch longitude, degrees")
      ->default_str("7.5");
  app.add_option(
      "--size-km", a->config.size_km,
      "triangle perimeter, out-and-return or free distance, km (default 40, 40, 15, 30)");
  app.add_option("--wind-mps", a->config.wind_mps, "wind speed, m/s (0-7)")->default_str("2");
  app.add_option("--wind-from", a->config.wind_from_deg,
                 "wind direction (from), degrees (default: drawn from the seed)");
  app.add_option("--date", a->config.date, "flight date, yyyy-mm-dd")->default_str("2022-07-16");
  app.add_option("--pilot", a->config.pilot, "pilot name for the header");
  app.add_option("--glider", a->config.glider, "glider type for the header");
  app.add_option("--defects", a->defects,
                 "defects to write: comma list of dup, spike, v, midnight");
  app.add_option("-o,--output", a->output, "IGC file to write (default: standard output)");
  app.add_flag("-q,--quiet", a->quiet, "no summary line on standard error");
  return [a]() {
    a->config.course = at_flags([&] { return sim::parse_course_kind(a->course); });
    a->config.defects = parse_defects(a->defects);
    const sim::SimFlight f = at_flags([&] { return sim::simulate_flight(a->config); });
    write_output(a->output, f.igc);
    if (!a->quiet) {
      std::fprintf(stderr,
                   "optiline: simulated %s flight, seed %llu: %lld fixes, planned %.1f km%s%s\n",
                   std::string(sim::course_kind_name(a->config.course)).c_str(),
                   static_cast<unsigned long long>(a->config.seed), static_cast<long long>(f.fixes),
                   f.planned_km, a->output.empty() ? "" : " -> ", a->output.c_str());
    }
    return 0;
  };
}

const int registered_simulate = register_command(
    {"simulate-flight", "write a seeded simulated paraglider flight (IGC) for examples and tests",
     configure_simulate, 60});

}  // namespace
}  // namespace optiline::cli
