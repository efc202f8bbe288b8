// The score arithmetic in words (xc_arithmetic.hpp). Every figure is read from the model, so a
// report from a saved score file shows what the scorer computed, never a re-derivation.
#include "model/xc_arithmetic.hpp"
#include "core/text.hpp"

#include <cmath>
#include <cstdio>

namespace optiline::model {
namespace {

using core::format_fixed;

std::string km(double v) { return format_fixed(v, 2) + " km"; }

/** "0.01" for 2 decimals. */
std::string step_of(int decimals) { return format_fixed(std::pow(10.0, -decimals), decimals); }

std::string percent(double fraction) { return format_fixed(100 * fraction, 3) + "%"; }

/** Names of the two ends of each leg, in the order of XcSolution::legs. */
std::vector<std::string> leg_names(const XcSolution& s, const XcTypeRule* rule) {
  std::vector<std::string> pts;
  const std::size_t n = s.legs.size();
  if (!s.closed) {
    pts.push_back("start");
    for (std::size_t i = 0; i < s.turnpoints.size(); ++i)
      pts.push_back("TP" + std::to_string(i + 1));
    pts.push_back("finish");
  } else {
    for (std::size_t i = 0; i < s.turnpoints.size(); ++i)
      pts.push_back("TP" + std::to_string(i + 1));
    if (rule && rule->kind == XcFlightKind::kOutAndReturn1 && pts.size() == 2)
      pts[1] = "TP2 (midpoint of the closing points)";
    if (!pts.empty()) pts.push_back(pts.front());
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(i + 1 < pts.size() ? pts[i] + " to " + pts[i + 1] : "");
  }
  return out;
}

}  // namespace

std::string score_formula(const XcSolution& s) {
  if (!s.found) return "no valid solution";
  const double perimeter = s.perimeter_km > 0 ? s.perimeter_km : s.distance_km;
  const std::string m = " x " + format_fixed(s.multiplier, 2) + " = " + format_fixed(s.score, 2);
  if (s.deducted_km > 0) return "(" + km(perimeter) + " - " + km(s.deducted_km) + ")" + m;
  return km(perimeter) + m;
}

std::vector<XcVerifyStep> verification_steps(const XcRulesInfo& rules, const XcSolution& s) {
  std::vector<XcVerifyStep> out;
  if (!s.found) {
    out.push_back({"result", "no valid solution of this type"});
    return out;
  }
  const XcTypeRule* rule = type_rule(rules, s);
  const int ld = rules.leg_decimals, fd = rules.final_decimals;
  const std::string earth = rules.earth_model == EarthModel::kWgs84
                                ? "the WGS84 ellipsoid (geodesic, Karney)"
                                : "the FAI sphere (R = 6371.0 km, haversine)";
  out.push_back({"earth model", "distances on " + earth});
  const std::vector<std::string> names = leg_names(s, rule);
  const double cyl = rule ? rule->cylinder_radius_km : 0;
  std::string sum_text;
  double sum = 0;
  for (std::size_t i = 0; i < s.legs.size(); ++i) {
    const XcLeg& l = s.legs[i];
    std::string d;
    if (l.measured_km > 0) {
      d = format_fixed(l.measured_km, 6) + " km measured, rounded to " + step_of(ld) + " km";
      if (cyl > 0) d += ", less the turnpoint cylinder(s) of " + km(cyl);
      d += ": ";
    }
    d += km(l.km);
    out.push_back(
        {"leg " + std::to_string(i + 1) + (names[i].empty() ? "" : " (" + names[i] + ")"), d});
    sum_text += (i ? " + " : "") + format_fixed(l.km, ld);
    sum += l.km;
  }
  const double perimeter = s.perimeter_km > 0 ? s.perimeter_km : s.distance_km;
  out.push_back({s.closed ? "perimeter" : "distance", sum_text + " = " + format_fixed(sum, fd + 2) +
                                                          " km, rounded to " + step_of(fd) +
                                                          " km: " + km(perimeter)});
  if (rule && (rule->min_leg_fraction > 0 || rule->max_leg_fraction > 0) && perimeter > 0) {
    std::string d = "of " + km(perimeter) + ":";
    for (std::size_t i = 0; i < s.legs.size(); ++i)
      d += (i ? ", " : " ") + percent(s.legs[i].km / perimeter);
    d += "; each must be";
    if (rule->min_leg_fraction > 0) d += " at least " + percent(rule->min_leg_fraction);
    if (rule->min_leg_fraction > 0 && rule->max_leg_fraction > 0) d += " and";
    if (rule->max_leg_fraction > 0) d += " at most " + percent(rule->max_leg_fraction);
    // A found solution met the scorer's test (legs_within_fractions, candidate.cpp): the rule
    // is decided there, not compared again here.
    d += ": met";
    out.push_back({"leg shares", d});
  }
  if (rule && rule->min_distance_km > 0) {
    out.push_back({"minimum distance",
                   km(perimeter) +
                       (perimeter >= rule->min_distance_km ? " is at least " : " is below ") +
                       km(rule->min_distance_km)});
  }
  if (s.closed) {
    std::string how;
    if (rule) {
      std::string parts;
      if (rule->closing_fixed_km > 0 || rule->closing_relative <= 0)
        parts = km(rule->closing_fixed_km);
      if (rule->closing_relative > 0) {
        const std::string rel =
            format_fixed(100 * rule->closing_relative, 0) + "% of " + km(perimeter);
        parts = parts.empty() ? rel : "max(" + parts + ", " + rel + ")";
      }
      how = parts + ", rounded to " + step_of(ld) + " km = ";
    }
    out.push_back({"closing gap",
                   format_fixed(s.closing_km, 6) + " km between the closing points; limit " + how +
                       km(s.closing_limit_km) + ": closed"});  // found: close_flight closed it
    std::string ded;
    if (s.deducted_km > 0) {
      ded = "gap rounded to " + step_of(ld) + " km and deducted: " + km(perimeter) + " - " +
            km(s.deducted_km) + " = " + km(s.scored_distance_km);
    } else {
      ded = "nothing deducted";
      if (rule && rule->closing_free_km > 0) {
        ded += " (a gap up to " + km(rule->closing_free_km) + " is free)";
      }
      ded += ": " + km(s.scored_distance_km > 0 ? s.scored_distance_km : perimeter);
    }
    out.push_back({"deduction", ded});
  }
  const double scored = s.scored_distance_km > 0 ? s.scored_distance_km : perimeter;
  out.push_back({"multiplier", km(scored) + " x " + format_fixed(s.multiplier, 2) + " = " +
                                   format_fixed(scored * s.multiplier, fd + 3) + " points"});
  out.push_back(
      {"final rounding", "to " + step_of(fd) + ": " + format_fixed(s.score, fd) + " points"});
  return out;
}

}  // namespace optiline::model

namespace optiline::model {
namespace {

/** Seconds of day of an ISO 8601 time "yyyy-mm-ddThh:mm:ssZ" or "hh:mm:ssZ" (-1: none). */
double seconds_of_day(const std::string& iso) {
  const auto t = iso.find('T');
  const std::string hms = t == std::string::npos ? iso : iso.substr(t + 1);
  int h = 0, m = 0, sec = 0;
  if (std::sscanf(hms.c_str(), "%d:%d:%d", &h, &m, &sec) != 3) return -1;
  return h * 3600.0 + m * 60.0 + sec;
}

/** Time from `a` to `b`, s, across midnight when b's time of day is earlier (-1: untimed). */
double between_s(const XcPoint& a, const XcPoint& b) {
  const double ta = seconds_of_day(a.time_utc), tb = seconds_of_day(b.time_utc);
  if (a.fix < 0 || b.fix < 0 || ta < 0 || tb < 0) return -1;
  return tb >= ta ? tb - ta : tb + 86400 - ta;
}

std::string rule_percent(double p) { return format_fixed(p, std::round(p) == p ? 0 : 1) + "%"; }

}  // namespace

double leg_share_percent(const XcSolution& s, std::size_t leg) {
  double sum = 0;
  for (const XcLeg& l : s.legs) sum += l.km;
  return leg < s.legs.size() && sum > 0 ? 100 * s.legs[leg].km / sum : 0;
}

std::string leg_share_text(const XcSolution& s, std::size_t leg) {
  if (leg >= s.legs.size() || leg_share_percent(s, leg) <= 0) return "";
  const double share = leg_share_percent(s, leg);
  std::string t = format_fixed(share, 2) + "%";
  if (s.min_leg_percent > 0) {
    t += (share >= s.min_leg_percent ? " >= " : " < ") + rule_percent(s.min_leg_percent);
  }
  if (s.max_leg_percent > 0) {
    t += (share <= s.max_leg_percent ? " <= " : " > ") + rule_percent(s.max_leg_percent);
  }
  return t;
}

std::vector<XcLegTiming> leg_timings(const XcSolution& s) {
  std::vector<std::pair<std::string, XcPoint>> pts;
  if (!s.closed && !s.endpoints.empty()) pts.emplace_back("start", s.endpoints.front());
  for (std::size_t i = 0; i < s.turnpoints.size(); ++i) {
    pts.emplace_back("TP" + std::to_string(i + 1), s.turnpoints[i]);
  }
  if (!s.closed && s.endpoints.size() > 1) pts.emplace_back("finish", s.endpoints.back());
  std::vector<XcLegTiming> out;
  for (std::size_t i = 0; i < s.legs.size() && i < pts.size(); ++i) {
    XcLegTiming l;
    l.from = pts[i].first;
    l.from_utc = pts[i].second.time_utc;
    l.km = s.legs[i].km;
    if (i + 1 < pts.size()) {
      l.to = pts[i + 1].first;
      l.to_utc = pts[i + 1].second.time_utc;
      l.duration_s = between_s(pts[i].second, pts[i + 1].second);
    } else if (s.closed && s.closing.size() > 1 && !pts.empty()) {
      // The closing leg (last turnpoint back to TP1) is flown in two parts around the
      // start/finish: to the closing end, and from the closing start to TP1.
      l.to = pts.front().first + " (via the closing points)";
      const double back = between_s(pts[i].second, s.closing.back());
      const double out_s = between_s(s.closing.front(), pts.front().second);
      l.duration_s = back < 0 || out_s < 0 ? -1 : back + out_s;
    } else {
      break;
    }
    if (l.duration_s > 0) l.speed_kmh = l.km / (l.duration_s / 3600.0);
    out.push_back(l);
  }
  return out;
}

double route_duration_s(const XcSolution& s) {
  const std::vector<XcPoint>& ends = s.closed ? s.closing : s.endpoints;
  if (!s.found || ends.size() < 2) return -1;
  return between_s(ends.front(), ends.back());
}

}  // namespace optiline::model
