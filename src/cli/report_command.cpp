// `optiline report INPUT... -o DIR`: one HTML report (and PNG/SVG plates) from saved results,
// course files (solved here with default options) and IGC files (scored here with default rules).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "cli/airspace_options.hpp"
#include "cli/command.hpp"
#include "cli/option_flags.hpp"
#include "cli/terrain_options.hpp"
#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"
#include "report/html_report.hpp"
#include "report/report_input.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

OPTILINE_DECLARE_EMBEDDED(examples)

namespace optiline::cli {

std::string read_input_text(const std::string& input) {
  constexpr std::size_t kMaxBytes = 512u << 20;
  if (input.rfind("embedded:", 0) != 0) return core::read_file(input, kMaxBytes);
  const std::string name = input.substr(9);
  auto f = core::find_embedded(embedded::examples(), name);
  if (!f) f = core::find_embedded(embedded::examples(), name + ".json");
  if (!f) throw core::InputError(input, "no embedded example of that name");
  return std::string(f->data);
}

namespace {

/** Reads the IGC file a lean score names (as written, else beside the score file) and puts its
 *  scored flight's track back into the score. */
void add_track_from_igc(model::XcScore& s, const std::string& score_file) {
  std::filesystem::path igc_path(s.file);
  if (!std::filesystem::exists(igc_path) && igc_path.is_relative()) {
    const std::filesystem::path beside =
        std::filesystem::path(score_file).parent_path() / igc_path.filename();
    if (std::filesystem::exists(beside)) igc_path = beside;
  }
  if (!std::filesystem::exists(igc_path)) {
    throw core::InputError(score_file,
                           "the score has no track (written without --track) and "
                           "the IGC file it names, " +
                               s.file + ", is not there to reread");
  }
  xc::reload_track(s, xc::read_igc(igc_path));
}

}  // namespace

/** Turns one input (a result, course or IGC file, or embedded:NAME) into a report entry,
 *  running the ski or XC engine where the input is not yet a result. Shared with `demo`. */
report::ReportEntry load_report_input(const std::string& input, const std::string& rules,
                                      const RunArgs& runs) {
  const std::string text = read_input_text(input);
  switch (report::classify_input(text, input)) {
    case report::InputKind::kSkiResult:
      return report::parse_result(text, input);
    case report::InputKind::kXcScore: {
      report::ReportEntry e = report::parse_result(text, input);
      if (auto* s = std::get_if<model::XcScore>(&e.result)) {
        // A lean score (written without --track): its plates draw the track of the IGC file it
        // was scored from, reread here.
        if (s->track.lat.empty() && s->stats.fixes > 0) add_track_from_igc(*s, input);
      }
      return e;
    }
    case report::InputKind::kCourse: {
      const ski::Course course = ski::parse_course(text, input);
      ski::SolveOptions o;
      o.progress = false;
      model::SkiResult res = ski::solve_course(course, o);
      if (!runs.runs.empty()) attach_runs(course, res, o, runs);
      return {input, std::move(res), report::EntryOrigin::kSolvedCourse};
    }
    case report::InputKind::kIgc: {
      const xc::IgcFile igc = xc::parse_igc(text, input);
      xc::ScoreOptions o;
      o.trace_search = true;     // the report's tree plate needs it
      o.prove_all_types = true;  // the report lists every type: prove each one
      const xc::RuleSet rs = at_flags([&] { return xc::load_rules(rules); });
      return {input, xc::score_flight(igc, rs, o), report::EntryOrigin::kScoredIgc};
    }
  }
  throw core::InputError(input, "unrecognised input");
}

namespace {

struct ReportArgs {
  std::vector<std::string> inputs;
  std::string output = "out/report";
  std::string date;
  bool no_timings = false;
  bool pdf = false;
  std::string template_dir;
  std::string rules = "xcontest";
  std::string title;
  RunArgs runs;
  AirspaceArgs airspace;
  std::vector<std::string> terrain;  // --terrain, in order
};

CommandRun configure_report(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  app.add_option("INPUT", args->inputs,
                 "result JSON (optiline-ski-result/1, optiline-xc-score/1), course JSON "
                 "(optiline-course/1, solved with default options) or IGC file (scored), or "
                 "embedded:NAME")
      ->required();
  app.add_option("-o,--output", args->output, "output folder (report.html and plates/)")
      ->default_str("out/report");
  app.add_flag("--no-timings", args->no_timings,
               "leave recorded compute times out of the report, so solves made on the fly give "
               "byte-identical HTML");
  app.add_option(
      "--date", args->date,
      "date shown in the report (default: SOURCE_DATE_EPOCH, else none; never the clock)");
  app.add_flag("--pdf", args->pdf,
               "also write DIR/report.pdf (Cairo PDF: summary, key tables, every plate as "
               "vectors), for printing or mailing");
  app.add_option("--rules", args->rules, "rule set for IGC inputs")->default_str("xcontest");
  app.add_option("--title", args->title,
                 "report title (default: what it is about: pilot, date and score, or course and "
                 "time)");
  app.add_option("--template-dir", args->template_dir,
                 "read templates from this folder instead of the embedded ones (development; "
                 "also OPTILINE_TEMPLATE_DIR)");
  add_run_options(app, args->runs);
  add_airspace_options(app, args->airspace);
  add_terrain_options(app, args->terrain);
  return [args]() {
    check_run_args(args->runs);

    report::ReportOptions o;
    o.title = args->title;
    o.date = report::report_date(args->date);
    o.timings = !args->no_timings;
    o.pdf = args->pdf;
    o.template_dir = args->template_dir;
    const auto airspace = load_airspace(args->airspace);
    const auto terrain = load_terrain(args->terrain);
    std::vector<report::ReportEntry> entries;
    {
      core::Progress progress("reading inputs", args->inputs.size());
      for (std::size_t i = 0; i < args->inputs.size(); ++i) {
        entries.push_back(load_report_input(args->inputs[i], args->rules, args->runs));
        if (auto* s = std::get_if<model::XcScore>(&entries.back().result)) {
          check_ground_and_airspace(*s, terrain.get(), airspace.get());
        }
        if (args->inputs.size() > 1) progress.update(i + 1);
      }
    }
    if (!args->runs.runs.empty()) {
      // Runs are compared on the courses solved here (optiline-course/1 inputs).
      bool attached = false;
      for (const auto& e : entries) {
        const auto* ski = std::get_if<model::SkiResult>(&e.result);
        attached = attached || (ski && !ski->runs.empty());
      }
      if (!attached)
        throw core::InputError("--run", "needs a course input (optiline-course/1) to compare with");
    }
    const auto stats = report::write_report(entries, args->output, o);
    std::printf("wrote %s (%d plates as PNG and SVG in %s/plates; plates rendered in %.0f ms)\n",
                stats.html.string().c_str(), stats.plates, args->output.c_str(), stats.render_ms);
    if (!stats.pdf.empty()) std::printf("wrote %s\n", stats.pdf.string().c_str());
    return 0;
  };
}

const int registered_report = register_command(
    {"report", "HTML report with plates from results, courses or IGC files", configure_report, 60});

}  // namespace
}  // namespace optiline::cli
