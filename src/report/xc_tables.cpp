// Tables of a scored flight for the HTML section and the PDF (xc_tables.hpp).
#include "report/xc_tables.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"
#include "model/json.hpp"
#include "model/xc_local_time.hpp"
#include "render/cairo/draw.hpp"

namespace optiline::report {
namespace {

VerifyBox solution_box(const model::XcRulesInfo& rules, const model::XcSolution& sol,
                       const std::string& title) {
  return {title, model::score_formula(sol), model::json_name(sol.status), false,
          model::verification_steps(rules, sol)};
}

/** The claim's box: claimed vs found, each check, each point's match, then its arithmetic. */
VerifyBox claim_box(const model::XcRulesInfo& rules, const model::XcClaim& c) {
  VerifyBox box{std::string("Claim ") + (c.valid ? "VALID" : "NOT VALID") + " (" + c.type + ", " +
                    c.file + ")",
                model::score_formula(c.solution),
                c.valid ? "valid" : "not valid",
                true,
                {}};
  auto step = [&](const std::string& k, const std::string& v) { box.steps.push_back({k, v}); };
  step("claimed vs found",
       "claimed " + num(c.claimed_score, 2) + " points, computed " + num(c.computed_score, 2) +
           " under the rules from the matched fixes" +
           (c.scored_from == "claimed positions"
                ? " (not on the track; " + num(c.position_score, 2) + " at the claimed positions)"
                : "") +
           "; optimum " + num(c.optimum_score, 2) + " (" + c.optimum_type + ")" +
           (c.better_by > 0 ? ", better by " + num(c.better_by, 2) : ""));
  for (const auto& k : c.checks) step(k.check, std::string(k.ok ? "ok: " : "FAILS: ") + k.detail);
  for (const auto& p : c.points) {
    step(p.role, latlon_text(p.lat, p.lon) + (p.time_utc.empty() ? "" : " at " + p.time_utc) +
                     (p.matched ? " → fix " + std::to_string(p.fix.fix) + " (IGC line " +
                                      std::to_string(p.fix.igc_line) + ", " + p.matched_by + ", " +
                                      num(p.offset_m, 0) + " m off)"
                                : " → no fix matched"));
  }
  if (!c.optimum_detail.empty()) step("optimum", c.optimum_detail);
  if (c.solution.found) {
    for (const model::XcVerifyStep& st : model::verification_steps(rules, c.solution)) {
      box.steps.push_back(st);
    }
  }
  return box;
}

}  // namespace

std::string latlon_text(double lat, double lon) {
  return num(std::abs(lat), 5) + (lat >= 0 ? "° N " : "° S ") + num(std::abs(lon), 5) +
         (lon >= 0 ? "° E" : "° W");
}

const char* xc_status_meaning(model::XcStatus status) {
  switch (status) {
    case model::XcStatus::kOptimal:
      return "proven the best solution of its type (to the rule set's rounding)";
    case model::XcStatus::kDominated:
      return "not proven for its type: the search proved only that this type cannot beat the "
             "best score, so the solution shown is the best one found (score with --all-types to "
             "prove each type)";
    case model::XcStatus::kLimit:
      return "the search stopped at a time, node or memory limit: the best possible score is at "
             "most the upper bound";
    case model::XcStatus::kNoSolution:
      return "no valid solution of this type exists in the flight";
    case model::XcStatus::kClaim:
      return "a claimed solution, re-scored under the rules (not searched)";
  }
  return "unknown status";
}

TextTable xc_status_key_table(const model::XcScore& s) {
  TextTable t{{"status", "meaning"}, {false, false}, {}};
  std::vector<model::XcStatus> seen;
  for (const auto& sol : s.solutions) {
    if (std::find(seen.begin(), seen.end(), sol.status) != seen.end()) continue;
    seen.push_back(sol.status);
    t.rows.push_back({model::json_name(sol.status), xc_status_meaning(sol.status)});
  }
  return t;
}

std::vector<VerifyBox> xc_verification_boxes(const model::XcScore& s) {
  std::vector<VerifyBox> boxes;
  for (const auto& sol : s.solutions) {
    if (!sol.found) continue;
    const bool best = sol.type == s.best.type;
    VerifyBox box = solution_box(
        s.rules, sol, (sol.name.empty() ? sol.type : sol.name) + (best ? " (best)" : ""));
    box.open = best;
    boxes.push_back(std::move(box));
  }
  if (s.claim) boxes.push_back(claim_box(s.rules, *s.claim));
  return boxes;
}

std::vector<std::string> xc_point_cells(const std::string& label, const model::XcPoint& p,
                                        const std::optional<int>& utc_offset_min) {
  return {label,
          latlon_text(p.lat, p.lon),
          num(p.alt_m, 0),
          render::time_of_day(p.time_utc),
          utc_offset_min ? model::local_time_of_day(p.time_utc, *utc_offset_min) : "",
          std::to_string(p.fix),
          std::to_string(p.igc_line)};
}

TextTable xc_points_table(const model::XcScore& s) {
  const bool local = s.utc_offset_min.has_value();
  TextTable t;
  t.head = {"point", "position", "alt (m)", "UTC"};
  if (local) t.head.push_back("local (" + model::utc_offset_text(*s.utc_offset_min) + ")");
  t.head.insert(t.head.end(), {"fix", "IGC line"});
  t.numeric = {false, false, true, false};
  if (local) t.numeric.push_back(false);
  t.numeric.insert(t.numeric.end(), {true, true});
  const auto& b = s.best;
  auto add = [&](const std::string& label, const model::XcPoint& p) {
    auto cells = xc_point_cells(label, p, s.utc_offset_min);
    if (!local) cells.erase(cells.begin() + 4);
    t.rows.push_back(std::move(cells));
  };
  if (!b.endpoints.empty()) add("start", b.endpoints.front());
  if (!b.closing.empty()) add("closing start", b.closing.front());
  for (std::size_t i = 0; i < b.turnpoints.size(); ++i) {
    add("TP" + std::to_string(i + 1), b.turnpoints[i]);
  }
  if (b.closing.size() > 1) add("closing end", b.closing.back());
  if (b.endpoints.size() > 1) add("finish", b.endpoints.back());
  return t;
}

TextTable xc_legs_table(const model::XcSolution& b) {
  TextTable t{{"leg", "length (km)", "share", "from", "to", "time", "speed (km/h)"},
              {false, true, true, false, false, true, true},
              {}};
  const std::vector<model::XcLegTiming> timed = model::leg_timings(b);
  for (std::size_t i = 0; i < b.legs.size(); ++i) {
    const bool has = i < timed.size();
    const model::XcLegTiming l = has ? timed[i] : model::XcLegTiming{};
    auto end = [](const std::string& name, const std::string& iso) {
      return name + (iso.empty() ? "" : " " + render::time_of_day(iso));
    };
    t.rows.push_back({std::to_string(i + 1), num(b.legs[i].km, 2), model::leg_share_text(b, i),
                      has ? end(l.from, l.from_utc) : "", has ? end(l.to, l.to_utc) : "",
                      l.duration_s > 0 ? render::duration_hms(l.duration_s) : "—",
                      l.duration_s > 0 ? num(l.speed_kmh, 1) : "—"});
  }
  return t;
}

std::string xc_closing_text(const model::XcSolution& b) {
  if (!(b.closing_limit_km > 0 || b.closing_km > 0)) return "";
  return num(b.closing_km, 2) + " km of " + num(b.closing_limit_km, 2) + " km allowed";
}

std::string xc_airspace_text(const model::XcScore& s) {
  if (!s.airspace) return "";
  const model::XcAirspaceCheck& a = *s.airspace;
  std::string files;
  for (std::size_t i = 0; i < a.files.size(); ++i) files += (i ? ", " : "") + a.files[i];
  std::string classes;
  for (std::size_t i = 0; i < a.classes.size(); ++i) classes += (i ? ", " : "") + a.classes[i];
  return "Checked against " + std::to_string(a.airspaces_read) + " airspaces of " + files +
         (classes.empty() ? "" : " (classes or types " + classes + " only)") + ": " +
         std::to_string(a.violations.size()) + " violated, " + std::to_string(a.skipped.size()) +
         " skipped.";
}

TextTable xc_airspace_table(const model::XcScore& s) {
  TextTable t{{"airspace", "class", "floor - ceiling", "entered (UTC)", "left (UTC)", "entries",
               "fixes inside", "deepest (m)"},
              {false, false, false, false, false, true, true, true},
              {}};
  if (!s.airspace) return t;
  for (const auto& v : s.airspace->violations) {
    t.rows.push_back(
        {v.name, v.cls, v.floor + " - " + v.ceiling, v.enter_utc, v.exit_utc,
         std::to_string(v.entries), std::to_string(v.fixes_inside),
         v.max_vertical_inside_m ? num(*v.max_vertical_inside_m, 0) : std::string("— (GND-UNL)")});
  }
  return t;
}

TextTable xc_airspace_skipped_table(const model::XcScore& s) {
  TextTable t{{"airspace skipped", "reason"}, {false, false}, {}};
  if (!s.airspace) return t;
  for (const auto& k : s.airspace->skipped) t.rows.push_back({k.name, k.reason});
  return t;
}

std::string xc_ground_at_text(const model::XcGroundAt& g) {
  if (!g.ground_m || !g.above_ground_m) return "ground unknown (outside the terrain or no data)";
  const double h = *g.above_ground_m;
  return num(std::abs(h), 0) + " m " + (h < 0 ? "below" : "above") + " the ground (" +
         num(*g.ground_m, 0) + " m)";
}

std::string xc_terrain_text(const model::XcScore& s) {
  if (!s.terrain) return "";
  const model::XcTerrainCheck& t = *s.terrain;
  if (t.files.empty()) return t.skipped + ".";
  std::string files;
  for (std::size_t i = 0; i < t.files.size(); ++i) files += (i ? ", " : "") + t.files[i];
  const std::int64_t unknown = t.fixes_outside + t.fixes_no_data;
  return "Ground from " + files + ": take-off " + xc_ground_at_text(t.takeoff) + ", landing " +
         xc_ground_at_text(t.landing) +
         (t.min_above_ground_m
              ? "; lowest height above ground " + num(*t.min_above_ground_m, 0) + " m"
              : std::string()) +
         "; " + std::to_string(t.fixes - unknown) + " of " + std::to_string(t.fixes) +
         " fixes with a ground height" +
         (unknown > 0 ? " (" + std::to_string(t.fixes_outside) + " outside every tile, " +
                            std::to_string(t.fixes_no_data) + " over no data)"
                      : std::string()) +
         (t.fixes_below_ground > 0 ? ", " + std::to_string(t.fixes_below_ground) + " more than " +
                                         num(model::kXcBelowGroundM, 0) + " m below it"
                                   : std::string()) +
         ".";
}

}  // namespace optiline::report
