#include "report/html_report.hpp"

#include <kainjow/mustache.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"
#include "core/text.hpp"
#include "model/xc_arithmetic.hpp"
#include "model/xc_local_time.hpp"
#include "render/cairo/draw.hpp"
#include "render/plate.hpp"
#include "render/ski_plates.hpp"
#include "render/xc_plates.hpp"
#include "report/pdf_report.hpp"
#include "report/run_data.hpp"
#include "report/ski_tables.hpp"
#include "report/xc_tables.hpp"

namespace optiline::report {
namespace {

using Data = kainjow::mustache::data;

std::string opt_s(const std::optional<double>& t, int decimals = 2) {
  return t ? num(*t, decimals) + " s" : std::string("no feasible line");
}

/** A table row of key/value pairs, for the "facts" tables. */
Data fact(const std::string& key, const std::string& value) {
  Data d;
  d.set("key", key);
  d.set("value", value.empty() ? std::string("—") : value);
  return d;
}

Data list() { return Data(Data::type::list); }

using render::duration_hms;
using render::time_of_day;

/** The plates of one entry, rendered to files and to the figure list of the template. */
struct PlateJob {
  render::Plate plate;
  std::size_t entry = 0;
};

Data backend_facts(const model::BackendInfo& b) {
  Data rows = list();
  rows.push_back(fact("requested", model::json_name(b.requested)));
  rows.push_back(fact("used", model::json_name(b.used)));
  rows.push_back(fact("platform", b.platform));
  rows.push_back(fact("device", b.device));
  rows.push_back(fact("device type", model::json_name(b.device_type)));
  rows.push_back(fact("driver version", b.driver_version));
  rows.push_back(fact("kernel build options", b.build_options));
  rows.push_back(fact("precision", model::json_name(b.precision)));
  rows.push_back(fact("fallback reason", b.fallback_reason.empty() ? "none" : b.fallback_reason));
  return rows;
}

/** A recorded duration, or a note that the report was asked to leave measurements out. */
std::string recorded_ms(double ms, bool timings) {
  return timings ? num(ms, 1) + " ms" : "not shown (--no-timings)";
}

/** The turn model the solve used, with its own parameters: eq. 29's for the penalty model only
 *  (src/ski/README.md §Turn models). */
std::string turn_model_text(const model::SkiCourseEcho& c) {
  switch (c.turn_model) {
    case model::SkiTurnModel::kPenalty:
      return "penalty (paper eq. 29): upper " + num(c.penalty_upper, 3) + ", lower " +
             num(c.penalty_lower, 3) + ", power " + num(c.penalty_power, 2);
    case model::SkiTurnModel::kRadius:
      return "radius: minimum radius " + num(c.min_radius_m, 1) + " m, lateral limit " +
             (c.max_lateral_g > 0 ? num(c.max_lateral_g, 2) + " g" : std::string("none")) +
             ", a tighter turn " +
             (c.skid_lateral_g > 0 ? "skids at " + num(c.skid_lateral_g, 2) + " g"
                                   : std::string("stops the skier"));
    case model::SkiTurnModel::kCarve:
      return "carve: ski radius " + num(c.min_radius_m, 1) + " m, lateral limit " +
             num(c.max_lateral_g, 2) + " g, skid μ " + num(c.skid_mu, 3);
  }
  return model::json_name(c.turn_model);
}

Data ski_data(const model::SkiResult& r, const std::string& source, bool timings) {
  Data d;
  const auto& c = r.course;
  d.set("name", c.name.empty() ? std::string("(unnamed course)") : c.name);
  d.set("source", source);
  d.set("time", opt_s(r.time_s));
  d.set("no_elimination_time", opt_s(r.no_elimination.time_s));
  d.set("feasible", flag(r.time_s.has_value()));
  // The result records no partial line, so the report says what "infeasible" means here.
  d.set("stop_note", "on every line of this " + std::to_string(r.mesh.columns) +
                         "-column mesh through the " + std::to_string(c.gates.size()) +
                         " gates, the skier's speed falls to zero before the finish line at y " +
                         num(c.finish_y, 1) + " m.");
  if (r.time_s && r.no_elimination.time_s) {
    const double gap = *r.time_s - *r.no_elimination.time_s;
    d.set("gap", signed_num(gap, 2) + " s (" +
                     signed_num(100 * gap / std::max(1e-9, *r.no_elimination.time_s), 1) + "%)");
  } else {
    d.set("gap", "n/a");
  }
  d.set("mesh_summary",
        std::to_string(r.mesh.columns) + " columns × " + std::to_string(r.mesh.rows) + " rows");
  d.set("backend_used", model::json_name(r.backend.used));
  // Splits with the gain or loss against the previous gate and the no-elimination line; the
  // finish row (when feasible) is the template's total row.
  const TextTable split_table = ski_splits_table(r);
  Data splits = list();
  for (std::size_t k = 0; k < r.splits.size(); ++k) {
    Data row;
    const auto& cells = split_table.rows[k];
    const char* keys[] = {"gate", "pass", "pole", "t", "sector", "v_kmh", "ne_t", "delta"};
    for (std::size_t col = 0; col < cells.size(); ++col) row.set(keys[col], cells[col]);
    splits.push_back(row);
  }
  d.set("splits", splits);
  d.set("has_splits", flag(!r.splits.empty()));
  if (r.time_s) {
    const auto& finish = split_table.rows.back();
    d.set("finish_t", finish[3]);
    d.set("finish_sector", finish[4]);
    d.set("finish_v", finish[5]);
    d.set("finish_delta", finish[7]);
  }
  Data course = list();
  course.push_back(fact("course file", c.source.empty() ? source : c.source));
  course.push_back(fact("slope", num(c.slope_deg, 2) + "°"));
  course.push_back(
      fact("corridor x", "[" + num(c.corridor_x_min, 1) + ", " + num(c.corridor_x_max, 1) + "] m"));
  course.push_back(fact("start", "(" + num(c.start_x, 1) + ", " + num(c.start_y, 1) + ") m"));
  course.push_back(fact("gates", std::to_string(c.gates.size())));
  course.push_back(fact("finish", "y " + num(c.finish_y, 1) + " m, x [" + num(c.finish_x_min, 1) +
                                      ", " + num(c.finish_x_max, 1) + "] m"));
  course.push_back(fact("friction μ", num(c.mu, 4)));
  course.push_back(fact("drag k", num(c.k, 5) + " 1/m"));
  course.push_back(fact("gravity g", num(c.g, 3) + " m/s²"));
  course.push_back(fact("speed carry c", num(c.carry, 3)));
  course.push_back(fact("turn model", turn_model_text(c)));
  course.push_back(fact("pole clearance", num(c.clearance, 2) + " m"));
  d.set("course", course);
  Data solver = list();
  solver.push_back(fact("segment model", model::json_name(r.parameters.model)));
  solver.push_back(fact("exact (Pareto) mode", r.parameters.exact ? "yes" : "no"));
  solver.push_back(
      fact("main answer without turn penalty", r.parameters.no_elimination ? "yes" : "no"));
  solver.push_back(fact("mesh", std::to_string(r.mesh.columns) + " columns, " +
                                    std::to_string(r.mesh.rows) + " rows, " +
                                    std::to_string(r.mesh.rows_between) + " between key rows"));
  long long nodes = 0;
  for (const auto& row : r.mesh.row_list) nodes += row.nodes;
  solver.push_back(fact("mesh nodes", std::to_string(nodes)));
  solver.push_back(fact("segment simulations", std::to_string(r.simulations)));
  solver.push_back(fact("compute time (recorded)", recorded_ms(r.compute_ms, timings)));
  solver.push_back(fact("optiline version", r.version));
  d.set("solver", solver);
  d.set("backend", backend_facts(r.backend));
  Data conv = list();
  for (const auto& p : r.convergence) {
    Data row;
    row.set("columns", std::to_string(p.columns));
    row.set("time", p.time_s ? num(*p.time_s, 3) : "none");
    row.set("ne_time", p.no_elimination_time_s ? num(*p.no_elimination_time_s, 3) : "none");
    row.set("compute_ms", timings ? num(p.compute_ms, 1) : "—");
    row.set("simulations", std::to_string(p.simulations));
    conv.push_back(row);
  }
  d.set("convergence", conv);
  d.set("has_convergence", flag(!r.convergence.empty()));
  add_run_data(d, r);
  return d;
}

/** Rows of a text table as mustache data: each row a list of cells. */
Data table_rows(const TextTable& t) {
  Data rows = list();
  for (const auto& r : t.rows) {
    Data cells = list();
    for (const auto& c : r) cells.push_back(Data(c));
    Data row;
    row.set("cells", cells);
    rows.push_back(row);
  }
  return rows;
}

/** The airspace section's data (templates/xc_section.mustache, "Airspace"). */
void add_airspace_data(Data& d, const model::XcScore& s) {
  d.set("has_airspace", flag(s.airspace.has_value()));
  if (!s.airspace) return;
  d.set("airspace_text", xc_airspace_text(s));
  d.set("airspace_violations", table_rows(xc_airspace_table(s)));
  d.set("has_airspace_violations", flag(!s.airspace->violations.empty()));
  d.set("airspace_skipped", table_rows(xc_airspace_skipped_table(s)));
  d.set("has_airspace_skipped", flag(!s.airspace->skipped.empty()));
}

/** The solutions table, the status key and the verification boxes. */
void add_xc_solutions(Data& d, const model::XcScore& s) {
  const auto& b = s.best;
  Data sols = list();
  for (const auto& sol : s.solutions) {
    Data row;
    row.set("name", sol.name.empty() ? sol.type : sol.name);
    row.set("found", sol.found ? "yes" : "no");
    row.set("distance", sol.found ? num(sol.distance_km, 2) : "—");
    row.set("multiplier", num(sol.multiplier, 2));
    row.set("score", sol.found ? num(sol.score, 2) : "—");
    row.set("closing", sol.closing_limit_km > 0 || sol.closing_km > 0
                           ? num(sol.closing_km, 2) + " / " + num(sol.closing_limit_km, 2)
                           : "—");
    row.set("status", model::json_name(sol.status));
    row.set("unproven", flag(sol.status != model::XcStatus::kOptimal));
    row.set("formula", model::score_formula(sol));
    row.set("upper_bound", num(sol.upper_bound, 2));
    row.set("is_best", flag(sol.found && sol.type == b.type));
    sols.push_back(row);
  }
  d.set("solutions", sols);
  // Every status that appears, explained (in the order of first appearance).
  Data key = list();
  for (const auto& row : xc_status_key_table(s).rows) key.push_back(fact(row[0], row[1]));
  d.set("status_key", key);
  Data boxes = list();
  for (const VerifyBox& v : xc_verification_boxes(s)) {
    Data box;
    box.set("title", v.title);
    box.set("formula", v.formula);
    box.set("status", v.status);
    box.set("open", flag(v.open));
    Data steps = list();
    for (const auto& st : v.steps) {
      Data row;
      row.set("step", st.step);
      row.set("detail", st.detail);
      steps.push_back(row);
    }
    box.set("steps", steps);
    boxes.push_back(box);
  }
  d.set("verification", boxes);
}

/** The best solution's legs, route speed, points and closing. */
void add_xc_route(Data& d, const model::XcScore& s) {
  const auto& b = s.best;
  Data legs = list();
  for (const auto& cells : xc_legs_table(b).rows) {
    Data row;
    row.set("leg", cells[0]);
    row.set("km", cells[1]);
    row.set("percent", cells[2]);
    row.set("from", cells[3]);
    row.set("to", cells[4]);
    row.set("time", cells[5]);
    row.set("speed", cells[6]);
    legs.push_back(row);
  }
  d.set("legs", legs);
  d.set("has_legs", flag(!b.legs.empty()));
  if (const double route_s = model::route_duration_s(b); route_s > 0) {
    d.set("route_speed", num(b.distance_km / (route_s / 3600.0), 1) + " km/h average (" +
                             num(b.distance_km, 2) + " km in " + duration_hms(route_s) + ")");
  }
  // The points with every column; the template leaves out the local one without a time zone.
  Data points = list();
  const bool local = s.utc_offset_min.has_value();
  for (const auto& row_cells : xc_points_table(s).rows) {
    Data row;
    std::vector<std::string> cells = row_cells;
    if (!local) cells.insert(cells.begin() + 4, "");
    const char* keys[] = {"label", "position", "alt", "time", "local", "fix", "line"};
    for (std::size_t c = 0; c < 7; ++c) row.set(keys[c], cells[c]);
    points.push_back(row);
  }
  d.set("points", points);
  d.set("has_local", flag(local));
  d.set("utc_offset", local ? model::utc_offset_text(*s.utc_offset_min) : "");
  if (const std::string closing = xc_closing_text(b); !closing.empty()) d.set("closing", closing);
}

/** The rule set, the flight's facts and the solver's. */
void add_xc_facts(Data& d, const model::XcScore& s, const std::string& source, bool timings) {
  Data rules = list();
  rules.push_back(fact("rule set", s.rules.name));
  rules.push_back(fact("version", s.rules.version));
  rules.push_back(fact("earth model", model::json_name(s.rules.earth_model)));
  rules.push_back(fact("source", s.rules.source));
  rules.push_back(fact("source date", s.rules.source_date));
  d.set("rules", rules);
  d.set("rules_name", s.rules.name + (s.rules.version.empty() ? "" : " " + s.rules.version));
  const auto& st = s.stats;
  Data flight = list();
  flight.push_back(fact("IGC file", s.file.empty() ? source : s.file));
  if (!s.glider.empty()) flight.push_back(fact("glider", s.glider));
  if (!s.site.empty()) flight.push_back(fact("site", s.site));
  flight.push_back(fact("take-off", model::utc_and_local(st.takeoff.time_utc, s.utc_offset_min) +
                                        ", " + (s.site.empty() ? "" : s.site + ", ") +
                                        latlon_text(st.takeoff.lat, st.takeoff.lon) + ", " +
                                        num(st.takeoff.alt_m, 0) + " m"));
  flight.push_back(fact("landing", model::utc_and_local(st.landing.time_utc, s.utc_offset_min) +
                                       ", " + latlon_text(st.landing.lat, st.landing.lon) + ", " +
                                       num(st.landing.alt_m, 0) + " m"));
  flight.push_back(fact("duration", duration_hms(st.duration_s)));
  flight.push_back(fact("altitude", num(st.min_alt_m, 0) + " to " + num(st.max_alt_m, 0) + " m"));
  flight.push_back(fact("maximum climb", num(st.max_climb_mps, 1) + " m/s (over 20 s)"));
  flight.push_back(fact("track length", num(st.track_length_km, 2) + " km"));
  flight.push_back(fact("usable fixes", std::to_string(st.fixes)));
  flight.push_back(fact("flight scored", std::to_string(st.flight) + " of " +
                                             std::to_string(st.flights) + " detected"));
  flight.push_back(fact("time zone", s.utc_offset_min ? model::utc_offset_text(*s.utc_offset_min) +
                                                            " (HFTZN): local times beside UTC"
                                                      : std::string("not given (times are UTC)")));
  flight.push_back(fact("G record", s.g_record));
  if (s.terrain) flight.push_back(fact("terrain", xc_terrain_text(s)));
  d.set("flight", flight);
  Data solver = list();
  solver.push_back(fact("status", model::json_name(s.status)));
  solver.push_back(fact("proven upper bound", num(s.upper_bound, 2) + " points"));
  solver.push_back(fact("nodes expanded", std::to_string(s.nodes)));
  solver.push_back(fact("solver time (recorded)", recorded_ms(s.solver_ms, timings)));
  solver.push_back(fact("search trace", s.search ? "recorded" : "not recorded"));
  solver.push_back(fact("optiline version", s.version));
  d.set("solver", solver);
}

/** Every detected flight, the scored one marked, then each movement that is no flight. */
void add_xc_movements(Data& d, const model::XcScore& s) {
  Data detected = list();
  auto movement_row = [&](const model::XcDetectedFlight& fl, const std::string& number, bool scored,
                          const std::string& note) {
    Data row;
    row.set("flight", number);
    row.set("takeoff", model::utc_and_local(fl.takeoff.time_utc, s.utc_offset_min));
    row.set("landing", model::utc_and_local(fl.landing.time_utc, s.utc_offset_min));
    row.set("lines",
            std::to_string(fl.takeoff.igc_line) + "-" + std::to_string(fl.landing.igc_line));
    row.set("duration", duration_hms(fl.duration_s));
    row.set("fixes", std::to_string(fl.fixes));
    row.set("extent", num(fl.extent_km, 2));
    row.set("scored", flag(scored));
    row.set("note", note);
    row.set("reason", fl.reason);
    detected.push_back(row);
  };
  for (const auto& fl : s.flights) {
    movement_row(fl, std::to_string(fl.flight), fl.scored,
                 fl.scored ? std::string("scored") + (fl.ground_travel ? ", car-ride-like" : "")
                 : fl.ground_travel ? "car-ride-like, not scored"
                                    : "not scored");
  }
  for (const auto& fl : s.not_flights) movement_row(fl, "—", false, "not a flight");
  d.set("flights_detected", detected);
  d.set("has_flights_detected", flag(!s.flights.empty() || !s.not_flights.empty()));
}

/** The diagnostics, repeated messages (the same severity and text) once, with their true
 *  count and lines. */
void add_xc_diagnostics(Data& d, const model::XcScore& s) {
  struct Group {
    const model::XcDiagnostic* first;
    std::size_t count = 0;
    std::vector<std::string> lines;
  };
  std::vector<Group> groups;
  for (const auto& dg : s.diagnostics) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.first->severity == dg.severity && g.first->message == dg.message;
    });
    if (it == groups.end()) it = groups.insert(groups.end(), Group{&dg, 0, {}});
    ++it->count;
    if (dg.line > 0) it->lines.push_back(std::to_string(dg.line));
  }
  Data diags = list();
  for (const auto& g : groups) {
    Data row;
    std::string lines;
    constexpr std::size_t kShownLines = 12;
    for (std::size_t i = 0; i < g.lines.size() && i < kShownLines; ++i) {
      lines += (i ? ", " : "") + g.lines[i];
    }
    if (g.lines.size() > kShownLines) {
      lines += " … (" + std::to_string(g.lines.size() - kShownLines) + " more)";
    }
    row.set("count", std::to_string(g.count));
    row.set("lines", lines.empty() ? std::string("—") : lines);
    row.set("severity", model::json_name(g.first->severity));
    row.set("warning", flag(g.first->severity == model::XcSeverity::kWarning));
    row.set("message", g.first->message);
    diags.push_back(row);
  }
  d.set("diagnostics", diags);
  d.set("has_diagnostics", flag(!s.diagnostics.empty()));
  d.set("diagnostic_kinds", std::to_string(groups.size()));
  d.set("diagnostic_count", std::to_string(s.diagnostics.size()));
}

Data xc_data(const model::XcScore& s, const std::string& source, bool timings) {
  Data d;
  d.set("pilot", s.pilot.empty() ? std::string("(no pilot in the file)") : s.pilot);
  d.set("glider", s.glider);
  d.set("has_glider", flag(!s.glider.empty()));
  d.set("date", s.date);
  d.set("source", s.file.empty() ? source : s.file);
  const auto& b = s.best;
  d.set("best_name", b.name.empty() ? b.type : b.name);
  d.set("best_found", flag(b.found));
  d.set("best_score", num(b.score, 2));
  d.set("best_distance", num(b.distance_km, 2));
  d.set("best_multiplier", num(b.multiplier, 2));
  d.set("best_formula", model::score_formula(b));
  d.set("status", model::json_name(s.status));
  d.set("optimal", flag(s.status == model::XcStatus::kOptimal));
  d.set("upper_bound", num(s.upper_bound, 2));
  add_xc_solutions(d, s);
  add_xc_route(d, s);
  add_xc_facts(d, s, source, timings);
  add_xc_movements(d, s);
  add_xc_diagnostics(d, s);
  add_airspace_data(d, s);
  return d;
}

double process_cpu_ms() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string report_date(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  if (!env || !*env) return "";
  const std::string s(env);
  if (s.find_first_not_of("0123456789") != std::string::npos || s.size() > 15) {
    throw core::InputError("SOURCE_DATE_EPOCH",
                           "expected a non-negative integer (seconds since "
                           "1970-01-01 UTC), got \"" +
                               s + "\"");
  }
  const std::time_t t = static_cast<std::time_t>(std::stoll(s));
  std::tm tm{};
  if (!gmtime_r(&t, &tm)) throw core::InputError("SOURCE_DATE_EPOCH", "out of range: " + s);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

namespace {

/** Step 1: every plate of every entry, in report order. */
std::vector<PlateJob> collect_plates(const std::vector<ReportEntry>& entries) {
  std::vector<PlateJob> jobs;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string prefix = std::to_string(i + 1) + "-";
    std::vector<render::Plate> plates;
    if (const auto* ski = std::get_if<model::SkiResult>(&entries[i].result)) {
      plates = render::ski_plates(*ski, prefix + "ski-");
    } else {
      plates = render::xc_plates(std::get<model::XcScore>(entries[i].result), prefix + "xc-");
    }
    for (auto& p : plates) jobs.push_back({std::move(p), i});
  }
  return jobs;
}

/** Rendered bytes of every plate, by job index. */
struct RenderedPlates {
  std::vector<std::string> png, svg;
};

/** Step 2: renders every plate to PNG and SVG. Plates are independent, so workers render them
 *  (two by default: the machine this targets has two cores); the bytes never depend on which
 *  worker finished first (SVG ids are renumbered per file). */
RenderedPlates render_plates(const std::vector<PlateJob>& jobs, const ReportOptions& options,
                             ReportStats& stats) {
  RenderedPlates out;
  out.png.resize(jobs.size());
  out.svg.resize(jobs.size());
  core::Progress progress("rendering plates", jobs.size());
  const auto r0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_ms();
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  // The raster (3-D) plates cost the most, so they start first, one per worker, and the 2-D
  // plates fill in around them.
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_partition(order.begin(), order.end(), [&](std::size_t k) {
    return jobs[k].plate.kind == render::PlateKind::k3d;
  });
  auto worker = [&](bool main_thread) {
    for (std::size_t i = next++; i < order.size(); i = next++) {
      const std::size_t k = order[i];
      try {
        out.png[k] = render::render_png(jobs[k].plate);
        out.svg[k] = render::render_svg(jobs[k].plate);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      ++done;
      // Progress is drawn by the calling thread only (it is not thread-safe).
      if (main_thread && options.progress) progress.update(done);
    }
  };
  const unsigned n_workers = options.threads > 0
                                 ? options.threads
                                 : std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < n_workers; ++i) pool.emplace_back(worker, false);
  worker(true);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (options.progress) progress.update(done);
  stats.render_ms = ms_since(r0);
  stats.render_cpu_ms = process_cpu_ms() - cpu0;
  return out;
}

/** The header line saying where the results came from. */
std::string provenance(const std::vector<ReportEntry>& entries) {
  std::size_t saved = 0, solved = 0, scored = 0;
  for (const auto& e : entries) {
    saved += e.origin == EntryOrigin::kSavedResult;
    solved += e.origin == EntryOrigin::kSolvedCourse;
    scored += e.origin == EntryOrigin::kScoredIgc;
  }
  if (saved == entries.size()) return "every figure below is drawn from the saved result JSON only";
  std::vector<std::string> parts;
  if (scored) parts.push_back(std::to_string(scored) + " IGC file(s) scored");
  if (solved) parts.push_back(std::to_string(solved) + " course(s) solved");
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? " and " : "") + parts[i];
  s += " for this report";
  if (saved) s += ", " + std::to_string(saved) + " saved result(s) read";
  return s + "; every figure is drawn from those results";
}

/** The headings of an entry's section, for the contents list (ids match the partials). */
Data section_toc(const ReportEntry& e) {
  Data toc = list();
  auto add = [&](const std::string& id, const std::string& title) {
    Data d;
    d.set("id", id);
    d.set("title", title);
    toc.push_back(d);
  };
  if (const auto* ski = std::get_if<model::SkiResult>(&e.result)) {
    if (!ski->splits.empty()) add("splits", "Gate splits");
    if (!ski->runs.empty()) {
      add("runs", "Athletes' runs");
      // Each run's own heading, in ranking order as the section lists them (run_data.cpp).
      const auto ranked = ranked_runs(*ski);
      for (std::size_t i = 0; i < ranked.size(); ++i) {
        add("run-" + std::to_string(i + 1),
            std::to_string(ranked[i]->rank) + ". " + model::run_label(*ranked[i]));
      }
    }
    add("course", "Course and skier");
    add("solver", "Solver");
    add("backend", "Backend");
    if (!ski->convergence.empty()) add("convergence", "Mesh convergence");
  } else {
    const auto& x = std::get<model::XcScore>(e.result);
    add("types", "Flight types");
    add("verification", "Verification");
    if (!x.best.legs.empty()) add("legs", "Legs");
    add("points", "Turnpoints and times");
    add("rules", "Rule set");
    add("flight", "Flight");
    add("solver", "Solver");
    if (!x.flights.empty()) add("flights", "Flights detected");
    if (x.airspace) add("airspace", "Airspace");
    add("diagnostics", "Diagnostics");
  }
  return toc;
}

/** Step 3: fills the templates with the entries and the rendered plates. */
std::string fill_templates(const std::vector<ReportEntry>& entries,
                           const std::vector<PlateJob>& jobs, const RenderedPlates& rendered,
                           const ReportOptions& options) {
  std::vector<Data> figures(entries.size(), list());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const auto& plate = jobs[k].plate;
    Data fig;
    fig.set("id", plate.id);
    fig.set("title", plate.title);
    fig.set("description", plate.description);
    fig.set("width", std::to_string(plate.width_px));
    fig.set("height", std::to_string(plate.height_px));
    // Vector plates as SVG (sharp on any screen and when zoomed), raster (3-D) plates as PNG;
    // both inline, so the report stays one file. Each is its own image document, so the ids
    // Cairo repeats in every SVG never meet.
    const bool raster = plate.kind == render::PlateKind::k3d;
    fig.set("src", raster ? "data:image/png;base64," + base64(rendered.png[k])
                          : "data:image/svg+xml;base64," + base64(rendered.svg[k]));
    fig.set("png", "plates/" + plate.id + ".png");
    fig.set("svg", "plates/" + plate.id + ".svg");
    fig.set("full", "plates/" + plate.id + (raster ? ".png" : ".svg"));
    figures[jobs[k].entry].push_back(fig);
  }
  Data root;
  root.set("title", options.title.empty() ? default_title(entries) : options.title);
  root.set("date", options.date);
  root.set("has_date", flag(!options.date.empty()));
  root.set("version", OPTILINE_VERSION);
  root.set("css", load_template("report.css", options.template_dir));
  root.set("input_count", std::to_string(entries.size()));
  root.set("provenance", provenance(entries));
  Data summary = list();
  Data sections = list();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Data sec;
    sec.set("anchor", "r" + std::to_string(i + 1));
    sec.set("index", std::to_string(i + 1));
    sec.set("figures", figures[i]);
    sec.set("toc_title", entry_title(entries[i]));
    sec.set("toc", section_toc(entries[i]));
    Data card;
    card.set("anchor", "r" + std::to_string(i + 1));
    if (const auto* ski = std::get_if<model::SkiResult>(&entries[i].result)) {
      Data sd = ski_data(*ski, entries[i].source, options.timings);
      sec.set("ski", sd);
      card.set("ski", sd);
    } else {
      Data xd =
          xc_data(std::get<model::XcScore>(entries[i].result), entries[i].source, options.timings);
      sec.set("xc", xd);
      card.set("xc", xd);
    }
    summary.push_back(card);
    sections.push_back(sec);
  }
  root.set("summary", summary);
  root.set("sections", sections);

  kainjow::mustache::mustache tmpl(load_template("report.mustache", options.template_dir));
  if (!tmpl.is_valid()) {
    throw core::InputError("report.mustache", "template error: " + tmpl.error_message());
  }
  // Partials come from the same template source as the page.
  const std::string ski_partial = load_template("ski_section.mustache", options.template_dir);
  const std::string xc_partial = load_template("xc_section.mustache", options.template_dir);
  root.set("ski_section", kainjow::mustache::partial([ski_partial] { return ski_partial; }));
  root.set("xc_section", kainjow::mustache::partial([xc_partial] { return xc_partial; }));
  const std::string html = tmpl.render(root);
  if (!tmpl.is_valid()) {
    throw core::InputError("report.mustache", "template error: " + tmpl.error_message());
  }
  return html;
}

}  // namespace

std::string entry_title(const ReportEntry& e) {
  if (const auto* ski = std::get_if<model::SkiResult>(&e.result)) {
    const std::string name = ski->course.name.empty() ? e.source : ski->course.name;
    return "Ski line: " + name + ", " +
           (ski->time_s ? num(*ski->time_s, 2) + " s" : std::string("no feasible line"));
  }
  const auto& x = std::get<model::XcScore>(e.result);
  std::string t = "XC flight: " + (x.pilot.empty() ? std::string("unknown pilot") : x.pilot);
  if (!x.date.empty()) t += ", " + x.date;
  if (x.best.found) {
    t += ", " + num(x.best.score, 2) + " points (" +
         (x.best.name.empty() ? x.best.type : x.best.name) + ")";
  }
  return t;
}

std::string default_title(const std::vector<ReportEntry>& entries) {
  if (entries.empty()) return "optiline report";
  if (entries.size() <= 2) {
    std::string t;
    for (std::size_t i = 0; i < entries.size(); ++i)
      t += (i ? " · " : "") + entry_title(entries[i]);
    return t;
  }
  return std::to_string(entries.size()) + " results: " + entry_title(entries[0]) + " · " +
         entry_title(entries[1]) + " · …";
}

ReportStats write_report(const std::vector<ReportEntry>& entries, const std::filesystem::path& dir,
                         const ReportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ReportStats stats;
  std::error_code ec;
  std::filesystem::create_directories(dir / "plates", ec);
  if (ec)
    throw core::OutputError("cannot create " + (dir / "plates").string() + ": " + ec.message());
  const std::vector<PlateJob> jobs = collect_plates(entries);
  const RenderedPlates rendered = render_plates(jobs, options, stats);
  // Templates are filled before any file is written, so a template error leaves no output.
  const std::string html = fill_templates(entries, jobs, rendered, options);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    core::write_file_atomic(dir / "plates" / (jobs[k].plate.id + ".png"), rendered.png[k]);
    core::write_file_atomic(dir / "plates" / (jobs[k].plate.id + ".svg"), rendered.svg[k]);
  }
  stats.plates = static_cast<int>(jobs.size());
  stats.html = dir / "report.html";
  core::write_file_atomic(stats.html, html);
  if (options.pdf) {
    std::vector<PdfPlate> pdf_plates;
    for (const auto& j : jobs) pdf_plates.push_back({&j.plate, j.entry});
    stats.pdf = dir / "report.pdf";
    core::write_file_atomic(
        stats.pdf, render_pdf(entries, pdf_plates,
                              options.title.empty() ? default_title(entries) : options.title,
                              provenance(entries), pdf_date()));
  }
  stats.total_ms = ms_since(t0);
  return stats;
}

}  // namespace optiline::report
