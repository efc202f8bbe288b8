// `optiline xc FLIGHT.igc`: the exact XC score of a flight under a rule set (src/xc/README.md).
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/airspace_options.hpp"
#include "cli/command.hpp"
#include "cli/option_flags.hpp"
#include "cli/terrain_options.hpp"
#include "cli/xc_heap.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/file_text.hpp"
#include "core/text.hpp"
#include "export/geo_export.hpp"
#include "model/xc_arithmetic.hpp"
#include "model/xc_local_time.hpp"
#include "render/cairo/draw.hpp"
#include "report/xc_tables.hpp"
#include "xc/claim.hpp"
#include "xc/flight.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::cli {
namespace {

struct XcArgs {
  std::string flight_file;
  std::string rules = "xcontest";
  std::string flight;  // 1-based number, "best", or empty: the default flight
  std::string output, geojson, kml, gpx, trace_search, claim;
  xc::ScoreOptions search;  // the search limits (add_search_limit_options)
  bool compact = false;
  bool track = false;  // the track in the score JSON (else a report rereads the IGC file)
  bool timings = false;
  bool list_rules = false;
  bool best_only = false;
  bool all_types = false;  // accepted for older scripts: every type is proven by default (the
                           // one default: README, "Every type is proven by default")
  bool summary = false;
  bool explain = false;
  AirspaceArgs airspace;
  std::vector<std::string> terrain;  // --terrain, in order
};

/** Where a point is: the site name where the file gives one (take-off), else coordinates. */
std::string place(const model::XcPoint& p, const std::string& site) {
  return (site.empty() ? "" : site + ", ") + report::latlon_text(p.lat, p.lon) + ", " +
         core::format_fixed(p.alt_m, 0) + " m";
}

/** One line per detected movement: each flight with why it counts, then what is no flight. */
std::string flights_text(const model::XcScore& s) {
  std::string t;
  auto row = [&](const model::XcDetectedFlight& fl, const std::string& name) {
    t += "         " + std::string(fl.scored ? "* " : "  ") + name + ": " +
         render::time_of_day(fl.takeoff.time_utc) + " to " +
         render::time_of_day(fl.landing.time_utc) + " UTC, " + render::duration_hms(fl.duration_s) +
         ", extent " + core::format_fixed(fl.extent_km, 2) + " km" +
         (fl.reason.empty() ? "" : "; " + fl.reason) + (fl.scored ? " (scored)" : "") + "\n";
  };
  for (const auto& fl : s.flights) row(fl, "flight " + std::to_string(fl.flight));
  for (const auto& fl : s.not_flights) row(fl, "not a flight");
  return t;
}

/** The legs of the best solution with times and speeds, and the route's average speed. */
std::string legs_text(const model::XcSolution& b) {
  std::string t;
  const std::vector<model::XcLegTiming> legs = model::leg_timings(b);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const model::XcLegTiming& l = legs[i];
    t += std::string(i == 0 ? "legs     " : "         ") + std::to_string(i + 1) + ". " + l.from +
         (l.from_utc.empty() ? "" : " " + render::time_of_day(l.from_utc)) + " to " + l.to +
         (l.to_utc.empty() ? "" : " " + render::time_of_day(l.to_utc)) + ": " +
         core::format_fixed(l.km, 2) + " km" +
         (l.duration_s > 0 ? " in " + render::duration_hms(l.duration_s) + ", " +
                                 core::format_fixed(l.speed_kmh, 1) + " km/h"
                           : "") +
         ", " + model::leg_share_text(b, i) + "\n";
  }
  const double route_s = model::route_duration_s(b);
  if (route_s > 0) {
    t += "speed    " + core::format_fixed(b.distance_km / (route_s / 3600.0), 1) +
         " km/h average over the route (" + core::format_fixed(b.distance_km, 2) + " km in " +
         render::duration_hms(route_s) + ")\n";
  }
  return t;
}

/** The diagnostics line, and the first warnings named (not only counted). */
std::string messages_text(const model::XcScore& s) {
  constexpr std::size_t kNamed = 5;
  std::vector<const model::XcDiagnostic*> warnings;
  for (const auto& d : s.diagnostics) {
    if (d.severity == model::XcSeverity::kWarning) warnings.push_back(&d);
  }
  std::string t = "messages " + std::to_string(s.diagnostics.size()) + " diagnostic(s), " +
                  std::to_string(warnings.size()) + " warning(s)" +
                  (warnings.empty() ? "" : ", the first:") + "\n";
  for (std::size_t i = 0; i < warnings.size() && i < kNamed; ++i) {
    t += "         " +
         (warnings[i]->line > 0 ? "line " + std::to_string(warnings[i]->line) + ": " : "") +
         warnings[i]->message + "\n";
  }
  if (warnings.size() > kNamed) {
    t += "         ... and " + std::to_string(warnings.size() - kNamed) +
         " more (the JSON and the report list them all)\n";
  }
  return t;
}

/** The claim's verdict and checks. */
std::string claim_text(const model::XcClaim& c) {
  std::string t =
      "claim    " + std::string(c.valid ? "VALID" : "NOT VALID") + ": " + c.type + ", claimed " +
      core::format_fixed(c.claimed_score, 2) +
      (c.scored_from == "claimed positions"
           ? ", not on the track: " + core::format_fixed(c.position_score, 2) +
                 " at the claimed positions (no score of this flight)"
           : ", computed from the matched fixes " + core::format_fixed(c.computed_score, 2)) +
      "\n";
  for (const auto& k : c.checks) {
    t += std::string("         ") + (k.ok ? "ok   " : "FAIL ") + k.check + ": " + k.detail + "\n";
  }
  return t + "         " + c.optimum_detail + "\n";
}

/** The short readable summary for a terminal (or --summary). */
std::string summary_text(const model::XcScore& s, const std::string& json_to) {
  const model::XcFlightStats& st = s.stats;
  std::string t;
  t += "flight   " + s.file + (s.pilot.empty() ? "" : ", " + s.pilot) +
       (s.glider.empty() ? "" : ", " + s.glider) + (s.date.empty() ? "" : ", " + s.date) + "\n";
  t += "take-off " + model::utc_and_local(st.takeoff.time_utc, s.utc_offset_min) + ", " +
       place(st.takeoff, s.site) + "\n";
  t += "landing  " + model::utc_and_local(st.landing.time_utc, s.utc_offset_min) + ", " +
       place(st.landing, "") + "\n";
  t += "duration " + render::duration_hms(st.duration_s) + ", maximum altitude " +
       core::format_fixed(st.max_alt_m, 0) + " m, maximum climb " +
       core::format_fixed(st.max_climb_mps, 1) + " m/s, track " +
       core::format_fixed(st.track_length_km, 2) + " km, " + std::to_string(st.fixes) + " fixes\n";
  t += "flights  " + std::to_string(st.flight) + " of " + std::to_string(st.flights) + " scored\n" +
       flights_text(s);
  t += "rules    " + s.rules.name + (s.rules.version.empty() ? "" : " " + s.rules.version) + " (" +
       model::json_name(s.rules.earth_model) + ")\n";
  t += "best     " + (s.best.name.empty() ? s.best.type : s.best.name) + "\n";
  t += "score    " + model::score_formula(s.best) + " points\n";
  if (s.best.found) t += legs_text(s.best);
  t += "status   " + model::json_name(s.status) +
       (s.status == model::XcStatus::kOptimal
            ? " (proven)"
            : " (best possible at most " + std::to_string(s.upper_bound) + ")") +
       "\n";
  t += messages_text(s);
  if (s.claim) t += claim_text(*s.claim);
  t += terrain_summary_text(s);
  t += airspace_summary_text(s);
  t += "JSON     " + json_to + "\n";
  return t;
}

/** The verification box of every found solution, best first, as text (--explain). */
std::string explain_text(const model::XcScore& s) {
  std::string t;
  auto box = [&](const model::XcSolution& sol, const std::string& title) {
    t += title + ": " + model::score_formula(sol) + " (" + model::json_name(sol.status) + ")\n";
    for (const model::XcVerifyStep& st : model::verification_steps(s.rules, sol)) {
      t += "  " + st.step + ": " + st.detail + "\n";
    }
  };
  if (s.best.found) box(s.best, "best: " + s.best.name);
  for (const auto& sol : s.solutions) {
    if (sol.found && sol.type != s.best.type) box(sol, sol.name);
  }
  if (s.claim) box(s.claim->solution, "claim: " + s.claim->type);
  return t;
}

/** One JSON line for the peer harness (run-all.sh): {best:{type,score,distance_km}, ms,
 *  optimal}. */
std::string compact_line(const model::XcScore& s, double total_ms) {
  nlohmann::json j;
  j["best"] = {{"type", s.best.name},
               {"code", s.best.type},
               {"score", s.best.score},
               {"distance_km", s.best.distance_km},
               {"multiplier", s.best.multiplier}};
  j["ms"] = std::round(s.solver_ms * 10) / 10;
  j["total_ms"] = std::round(total_ms * 10) / 10;
  j["optimal"] = s.status == model::XcStatus::kOptimal;
  j["upper_bound"] = s.upper_bound;
  j["nodes"] = s.nodes;
  j["fixes"] = s.stats.fixes;
  j["rules"] = s.rules.name;
  return j.dump() + "\n";
}

/** The flags of `optiline xc`, bound to `a`. */
void add_xc_options(CLI::App& app, XcArgs& a) {
  app.add_option("FLIGHT", a.flight_file, "IGC file to score");
  app.add_option("--rules", a.rules,
                 "rule set: xcontest, ffvl, fai, fai-cylinders, fai-oar, fai-oar2, xcleague "
                 "(case-insensitive), or a rule file FILE.json")
      ->default_str("xcontest");
  app.add_option("--flight", a.flight,
                 "flight to score when the file holds several: its number (1-based), or `best` "
                 "(score every flight, keep the best); default: the longest genuine flight")
      ->check([](const std::string& v) {
        return v == "best" || CLI::PositiveNumber(v).empty()
                   ? std::string()
                   : std::string("expected a flight number (1, 2, ...) or best");
      });
  app.add_option("-o,--output", a.output,
                 "score JSON (default: standard output when it is not a terminal)");
  app.add_option("--geojson", a.geojson, "also write the track and solution as GeoJSON");
  app.add_option("--kml", a.kml, "also write KML");
  app.add_option("--gpx", a.gpx, "also write the track as GPX");
  add_search_limit_options(app, a.search);
  add_airspace_options(app, a.airspace);
  add_terrain_options(app, a.terrain);
  app.add_option("--trace-search", a.trace_search,
                 "write the search record (rectangle tree, sampled nodes, bound history) to FILE "
                 "and include it in the score's `search` field");
  app.add_option("--claim", a.claim,
                 "verify a claim (JSON: type, turnpoints, closing or endpoints, score; see "
                 "README): exit 0 when valid and its score is right, 1 when not");
  app.add_flag("--track", a.track,
               "put the scored flight's track (positions, times, altitudes) in the score JSON; "
               "without it the JSON is lean and `optiline report` rereads the IGC file it names");
  app.add_flag("--timings", a.timings,
               "print where the time went (read, parse, detection, tree, bounds, seeds, search, "
               "results, output) to standard error");
  app.add_flag("--compact", a.compact,
               "print one JSON line {best:{type,score,distance_km},ms,optimal} (peer harness)");
  app.add_flag("--best-only", a.best_only,
               "prove only the best score (faster); types that cannot beat it are reported as "
               "dominated, not proven");
  app.add_flag("--all-types", a.all_types, "prove every flight type's optimum (the default)");
  app.add_flag("--summary", a.summary,
               "print a short readable summary to standard output (the default on a terminal); "
               "the JSON goes only to -o");
  app.add_flag("--explain", a.explain,
               "print the verification box of every solution (legs, rounding, gap, deduction, "
               "multiplier) to standard output; the JSON goes only to -o");
  app.add_flag("--list-rules", a.list_rules, "list the built-in rule sets and exit");
}

/** Milliseconds since the start and between laps (--timings). */
class Stopwatch {
 public:
  /** Since the previous lap (or the start), ms. */
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - clock_).count();
    clock_ = now;
    return ms;
  }
  /** From the start to now, ms. */
  double total_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_)
        .count();
  }
  /** From the start to the last lap, ms. */
  double lapped_ms() const {
    return std::chrono::duration<double, std::milli>(clock_ - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now(), clock_ = t0_;
};

/** The built-in rule sets, one a line (--list-rules). */
std::string rule_list_text() {
  std::string text;
  for (const std::string& n : xc::builtin_rule_names()) {
    const xc::RuleSet rs = xc::load_rules(n);
    text += n + "\t" + rs.title + " (" + rs.version + ", " +
            std::string(geo::earth_model_name(rs.earth)) + ")\n";
  }
  return text;
}

/** A scored flight and what its steps took. */
struct XcRun {
  model::XcScore score;
  double rules_ms = 0, read_ms = 0, parse_ms = 0;  ///< before the scorer
  xc::ScoreTimings st;                             ///< the scorer's own parts
};

/** Reads the rules, the flight and the claim, scores the flight and checks the claim, the
 *  ground clearance and the airspace. */
XcRun score_xc(const XcArgs& a, Stopwatch& watch) {
  XcRun run;
  const xc::RuleSet rules = at_flags([&] { return xc::load_rules(a.rules); });
  run.rules_ms = watch.lap();
  const core::FileText igc_text(a.flight_file, xc::kMaxIgcBytes);
  run.read_ms = watch.lap();
  const xc::IgcFile igc = xc::parse_igc(igc_text.text(), a.flight_file);
  run.parse_ms = watch.lap();
  std::optional<xc::Claim> claim;
  if (!a.claim.empty()) claim = xc::read_claim(a.claim);
  const auto airspace = load_airspace(a.airspace);
  const auto terrain = load_terrain(a.terrain);
  xc::ScoreOptions o = a.search;
  if (a.flight == "best") {
    o.best_flight = true;
  } else if (!a.flight.empty()) {
    o.flight = static_cast<std::size_t>(std::stoul(a.flight) - 1);
  }
  o.trace_search = !a.trace_search.empty();
  // The saved JSON proves what it shows (a report from it equals one from the IGC); the peer
  // harness line reports only the best, so it proves only the best.
  o.prove_all_types = !a.best_only && !a.compact;
  o.timings = &run.st;
  // The track is written only with --track; the ground, the airspace and the exports read it.
  o.keep_track = a.track || terrain != nullptr || airspace != nullptr || !a.geojson.empty() ||
                 !a.kml.empty() || !a.gpx.empty();
  watch.lap();
  run.score = at_flags([&] { return xc::score_flight(igc, rules, o); });
  watch.lap();  // the parts of score_flight are in st
  if (claim) run.score.claim = xc::check_claim(igc, rules, *claim, run.score);
  check_ground_and_airspace(run.score, terrain.get(), airspace.get());
  return run;
}

/** The side files: search trace, GeoJSON, KML, GPX (each when asked for). */
void write_xc_files(const XcArgs& a, const model::XcScore& score) {
  if (!a.trace_search.empty()) {
    write_output(a.trace_search, nlohmann::json(*score.search).dump() + "\n");
  }
  if (!a.geojson.empty()) write_output(a.geojson, exports::to_geojson(score));
  if (!a.kml.empty()) write_output(a.kml, exports::to_kml(score));
  if (!a.gpx.empty()) write_output(a.gpx, exports::to_gpx(score));
}

/** Where the time went, on standard error (--timings). */
void print_xc_timings(const XcRun& run, Stopwatch& watch) {
  const double output_ms = watch.lap();
  const xc::ScoreTimings& st = run.st;
  std::fprintf(stderr,
               "timings (ms): rules %.2f, read %.2f, parse %.2f, detection %.2f, tree %.2f, "
               "furthest bounds %.2f, seeds %.2f, search %.2f, results %.2f, output %.2f; "
               "total %.2f\n",
               run.rules_ms, run.read_ms, run.parse_ms, st.detect_ms, st.tree_ms, st.bounds_ms,
               st.seed_ms, st.search_ms, st.results_ms, output_ms, watch.lapped_ms());
}

/** The text for a person: the claim's verdict beside a JSON file, or the summary and the
 *  verification boxes (`human`). */
void print_xc_text(const XcArgs& a, const model::XcScore& score, bool human) {
  if (score.claim && !human) {
    // A claim's verdict is for a person: printed beside the JSON file (on standard error when
    // the JSON goes to standard output).
    const std::string verdict_text = claim_text(*score.claim);
    if (a.output.empty()) {
      std::fputs(verdict_text.c_str(), stderr);
    } else {
      write_output("", verdict_text);
    }
  }
  if (!human) return;
  std::string text;
  if (a.summary || !a.explain) {
    text += summary_text(
        score, a.output.empty() ? "not written (give -o FILE, or pipe the output)" : a.output);
  }
  if (a.explain) text += (text.empty() ? "" : "\n") + explain_text(score);
  write_output("", text);
}

/** `optiline xc` once its flags are parsed: exit 0, or 1 for a claim that is not valid. */
int run_xc(const XcArgs& a) {
  if (a.list_rules) {
    write_output("", rule_list_text());
    return 0;
  }
  if (a.flight_file.empty()) throw core::InputError("FLIGHT", "an IGC file is required");
  use_huge_page_heap(true);
  Stopwatch watch;
  XcRun run = score_xc(a, watch);
  model::XcScore& score = run.score;
  const int verdict = score.claim && !score.claim->valid ? 1 : 0;
  const double total_ms = watch.total_ms();
  write_xc_files(a, score);
  if (a.compact) {
    write_output(a.output, compact_line(score, total_ms));
    return verdict;
  }
  // A claim's verdict is for a person too: print it unless JSON is asked for on stdout.
  const bool human = a.summary || a.explain || (a.output.empty() && (::isatty(STDOUT_FILENO) == 1));
  if (!human || !a.output.empty()) {
    if (!a.track) score.track = {};
    write_output(a.output, nlohmann::json(score).dump(1) + "\n");
  }
  if (a.timings) print_xc_timings(run, watch);
  print_xc_text(a, score, human);
  return verdict;
}

CommandRun configure_xc(CLI::App& app) {
  auto a = std::make_shared<XcArgs>();
  add_xc_options(app, *a);
  return [a]() { return run_xc(*a); };
}

const int registered_xc = register_command(
    {"xc", "exact XC score of a flight (free flight, triangles, out-and-return) under a rule set",
     configure_xc, 20});

}  // namespace
}  // namespace optiline::cli
