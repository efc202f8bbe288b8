// `optiline demo [-o DIR]`: the report of the embedded examples of both engines, solved and
// scored here (the ski demo with a convergence sequence, the XC demo with the search trace).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/ski_solve.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "report/html_report.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

OPTILINE_DECLARE_EMBEDDED(examples)

namespace optiline::cli {
namespace {

constexpr const char* kDemoCourse = "gs-unsymmetric-realistic.json";

struct DemoArgs {
  std::string output = "out/demo";
  std::string date;
  bool no_timings = false;
  std::string template_dir;
  std::string course = kDemoCourse;
  std::string flight;  // empty: the first embedded sim-*.igc
  std::string backend = "auto";
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/** The embedded flight to score: the named one, else the first sim-*.igc, else any .igc. */
std::string pick_flight(const std::string& wanted) {
  std::vector<std::string> names;
  for (const auto& f : embedded::examples()) names.emplace_back(f.name);
  std::sort(names.begin(), names.end());
  if (!wanted.empty()) {
    if (std::find(names.begin(), names.end(), wanted) == names.end()) {
      throw core::InputError("--flight", "no embedded flight \"" + wanted + "\"");
    }
    return wanted;
  }
  for (const auto& n : names) {
    if (n.rfind("sim-", 0) == 0 && n.size() > 4 && n.substr(n.size() - 4) == ".igc") return n;
  }
  for (const auto& n : names) {
    if (n.size() > 4 && n.substr(n.size() - 4) == ".igc") return n;
  }
  throw core::InputError("examples", "no IGC flight is embedded in this build");
}

CommandRun configure_demo(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  app.add_option("-o,--output", args->output, "output folder")->default_str("out/demo");
  app.add_flag("--no-timings", args->no_timings,
               "leave recorded compute times out of the report, so solves made on the fly give "
               "byte-identical HTML");
  app.add_option("--date", args->date, "date shown in the report (default: SOURCE_DATE_EPOCH)");
  app.add_option("--course", args->course, "embedded course to solve")->default_str(kDemoCourse);
  app.add_option("--flight", args->flight,
                 "embedded IGC flight to score (default: first sim-*.igc)");
  app.add_option("--backend", args->backend, "ski backend: serial | opencl | auto")
      ->default_str("auto");
  app.add_option("--template-dir", args->template_dir,
                 "read templates from this folder (development)");
  return [args]() {
    std::vector<report::ReportEntry> entries;
    const auto t0 = std::chrono::steady_clock::now();
    {
      const ski::Course course = ski::load_course("embedded:" + args->course);
      ski::SolveOptions o;
      o.backend = enum_flag<model::Backend>("--backend", args->backend);
      o.convergence = {8, 16, 32, 64};
      model::SkiResult res = solve_ski(course, o);
      // The course's embedded example runs (simulated athletes: see examples/README-runs.md).
      const std::string stem = args->course.substr(0, args->course.rfind(".json"));
      std::vector<std::string> runs;
      for (const auto& f : embedded::examples()) {
        const std::string n(f.name);
        if (n.rfind(stem + "-run-", 0) == 0) runs.push_back("embedded:" + n);
      }
      std::sort(runs.begin(), runs.end());
      if (!runs.empty()) attach_runs(course, res, o, RunArgs{runs, {}, false, {}, {}});
      entries.push_back(
          {"embedded:" + args->course, std::move(res), report::EntryOrigin::kSolvedCourse});
    }
    const double ski_ms = ms_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    {
      const std::string name = pick_flight(args->flight);
      const auto file = core::find_embedded(embedded::examples(), name);
      const xc::IgcFile igc = xc::parse_igc(file->data, "embedded:" + name);
      xc::ScoreOptions o;
      o.trace_search = true;
      o.prove_all_types = true;  // the report lists every type: prove each one
      entries.push_back({"embedded:" + name, xc::score_flight(igc, xc::load_rules("xcontest"), o),
                         report::EntryOrigin::kScoredIgc});
    }
    const double xc_ms = ms_since(t1);
    report::ReportOptions ro;
    ro.title = "optiline demo: " + report::default_title(entries);
    ro.date = report::report_date(args->date);
    ro.timings = !args->no_timings;
    ro.template_dir = args->template_dir;
    const auto stats = report::write_report(entries, args->output, ro);
    std::printf("wrote %s: %d plates (PNG + SVG) in %s/plates\n", stats.html.string().c_str(),
                stats.plates, args->output.c_str());
    std::printf(
        "ski solve %.0f ms, xc score %.0f ms, plates rendered in %.0f ms (%.0f ms CPU), "
        "report written in %.0f ms\n",
        ski_ms, xc_ms, stats.render_ms, stats.render_cpu_ms, stats.total_ms);
    return 0;
  };
}

const int registered_demo = register_command(
    {"demo", "solve and score the embedded examples and write their report", configure_demo, 5});

}  // namespace
}  // namespace optiline::cli
