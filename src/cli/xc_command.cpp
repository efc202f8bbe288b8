// `optiline xc FLIGHT.igc`: the exact XC score of a flight under a rule set (XC.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/errors.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"
#if __has_include("xc/geo_export.hpp")
#include "xc/geo_export.hpp"
#define OPTILINE_XC_GEO_EXPORT 1
#endif

namespace optiline::cli {
namespace {

struct XcArgs {
  std::string flight_file;
  std::string rules = "xcontest";
  int flight = 0;  // 1-based; 0: the default flight
  std::string output, geojson, kml, gpx, trace_search;
  double max_time_s = 0;
  long long max_nodes = 0;
  std::size_t max_memory_mb = 1024;
  bool compact = false;
  bool list_rules = false;
  bool all_types = false;
};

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
  j["optimal"] = s.status == "optimal";
  j["upper_bound"] = s.upper_bound;
  j["nodes"] = s.nodes;
  j["fixes"] = s.stats.fixes;
  j["rules"] = s.rules.name;
  return j.dump() + "\n";
}

CommandRun configure(CLI::App& app) {
  auto a = std::make_shared<XcArgs>();
  app.add_option("FLIGHT", a->flight_file, "IGC file to score");
  app.add_option("--rules", a->rules,
                 "rule set: xcontest, ffvl, fai, fai-cylinders, fai-oar, fai-oar2, xcleague "
                 "(case-insensitive), or a rule file FILE.json")
      ->default_str("xcontest");
  app.add_option("--flight", a->flight, "flight to score when the file holds several (1-based)")
      ->check(CLI::PositiveNumber);
  app.add_option("-o,--output", a->output, "score JSON (default: standard output)");
  app.add_option("--geojson", a->geojson, "also write the track and solution as GeoJSON");
  app.add_option("--kml", a->kml, "also write KML");
  app.add_option("--gpx", a->gpx, "also write the track as GPX");
  app.add_option("--max-time", a->max_time_s, "stop the search after S seconds (status limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-memory", a->max_memory_mb,
                 "stop when the search queue would pass this many MiB (status limit; 0: none)")
      ->default_str("1024");
  app.add_option("--max-nodes", a->max_nodes, "stop after N expanded nodes (status limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--trace-search", a->trace_search,
                 "write the search record (rectangle tree, sampled nodes, bound history) to FILE "
                 "and include it in the score's `search` field");
  app.add_flag("--compact", a->compact,
               "print one JSON line {best:{type,score,distance_km},ms,optimal} (peer harness)");
  app.add_flag("--all-types", a->all_types,
               "prove every flight type's optimum (default: prove the best score; types that "
               "cannot beat it are reported as dominated)");
  app.add_flag("--list-rules", a->list_rules, "list the built-in rule sets and exit");
  return [a]() {
    if (a->list_rules) {
      std::string text;
      for (const std::string& n : xc::builtin_rule_names()) {
        const xc::RuleSet rs = xc::load_rules(n);
        text += n + "\t" + rs.title + " (" + rs.version + ", " +
                std::string(geo::earth_model_name(rs.earth)) + ")\n";
      }
      write_output("", text);
      return 0;
    }
    if (a->flight_file.empty()) throw core::InputError("FLIGHT", "an IGC file is required");
    const auto t0 = std::chrono::steady_clock::now();
    const xc::RuleSet rules = xc::load_rules(a->rules);
    const xc::IgcFile igc = xc::read_igc(a->flight_file);
    xc::ScoreOptions o;
    if (a->flight > 0) o.flight = static_cast<std::size_t>(a->flight - 1);
    o.max_time_s = a->max_time_s;
    o.max_nodes = a->max_nodes;
    o.max_memory_mb = a->max_memory_mb;
    o.trace_search = !a->trace_search.empty();
    o.prove_all_types = a->all_types;
    const model::XcScore score = xc::score_flight(igc, rules, o);
    const double total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!a->trace_search.empty()) {
      write_output(a->trace_search, nlohmann::json(*score.search).dump() + "\n");
    }
#ifdef OPTILINE_XC_GEO_EXPORT
    if (!a->geojson.empty()) write_output(a->geojson, xc::to_geojson(score));
    if (!a->kml.empty()) write_output(a->kml, xc::to_kml(score));
    if (!a->gpx.empty()) write_output(a->gpx, xc::to_gpx(score));
#else
    if (!a->geojson.empty() || !a->kml.empty() || !a->gpx.empty()) {
      throw core::InputError("--geojson/--kml/--gpx", "this build has no geographic export");
    }
#endif
    if (a->compact) {
      write_output(a->output, compact_line(score, total_ms));
    } else {
      write_output(a->output, nlohmann::json(score).dump(1) + "\n");
    }
    return 0;
  };
}

const int reg = register_command(
    {"xc", "exact XC score of a flight (free flight, triangles, out-and-return) under a rule set",
     configure, 20});

}  // namespace
}  // namespace optiline::cli
