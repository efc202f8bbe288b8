// Claim verification (claim.hpp; src/xc/README.md §Showing and verifying a score). The claim's own
// score comes from the same candidate formulas the solver proves optimal (candidate.hpp), evaluated
// on the claimed points through a TrackQueries whose start, finish and closing points are the
// claimed ones.
#include "xc/claim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "model/xc_arithmetic.hpp"
#include "xc/candidate.hpp"
#include "xc/igc_parser.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxClaimBytes = 1 << 20;
constexpr double kScoreTolerance = 0.005;  // claimed and computed scores agree to the 0.01 rounding

[[noreturn]] void fail(const std::string& path, const std::string& pointer,
                       const std::string& what) {
  throw core::InputError(core::where_json(path, pointer), what);
}

double number(const json& o, const char* key, const std::string& path, const std::string& ptr,
              double lo, double hi) {
  const auto it = o.find(key);
  if (it == o.end()) fail(path, ptr + "/" + key, "missing (expected a number)");
  if (!it->is_number()) fail(path, ptr + "/" + key, "expected a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "expected a number in [%g, %g]", lo, hi);
    fail(path, ptr + "/" + key, buf);
  }
  return v;
}

/** "2019-06-03T10:12:30Z" or "10:12:30" (a trailing Z optional); false when neither. */
bool parse_time(const std::string& t, std::string& date, std::int64_t& sec) {
  std::string clock = t;
  date.clear();
  if (t.size() >= 11 && t[10] == 'T') {
    date = t.substr(0, 10);
    clock = t.substr(11);
    if (date[4] != '-' || date[7] != '-') return false;
    for (int i : {0, 1, 2, 3, 5, 6, 8, 9}) {
      if (date[static_cast<std::size_t>(i)] < '0' || date[static_cast<std::size_t>(i)] > '9')
        return false;
    }
  }
  if (!clock.empty() && clock.back() == 'Z') clock.pop_back();
  int h = 0, m = 0, s = 0;
  char tail = 0;
  if (clock.size() != 8 || std::sscanf(clock.c_str(), "%2d:%2d:%2d%c", &h, &m, &s, &tail) != 3)
    return false;
  if (h > 23 || m > 59 || s > 59 || h < 0 || m < 0 || s < 0) return false;
  sec = h * 3600 + m * 60 + s;
  return true;
}

std::vector<ClaimPoint> points(const json& j, const char* key, const std::string& path) {
  std::vector<ClaimPoint> out;
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return out;
  const std::string ptr = std::string("/") + key;
  if (!it->is_array()) fail(path, ptr, "expected an array of points {lat, lon, time_utc}");
  if (it->size() > 8) fail(path, ptr, "expected at most 8 points");
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& p = (*it)[i];
    const std::string pp = ptr + "/" + std::to_string(i);
    if (!p.is_object()) fail(path, pp, "expected a point {lat, lon, time_utc}");
    ClaimPoint c;
    c.lat_deg = number(p, "lat", path, pp, -90, 90);
    c.lon_deg = number(p, "lon", path, pp, -180, 180);
    const auto t = p.find("time_utc");
    if (t != p.end() && !t->is_null()) {
      if (!t->is_string()) fail(path, pp + "/time_utc", "expected a string");
      c.time_utc = t->get<std::string>();
      std::int64_t sec = 0;
      if (!c.time_utc.empty()) {
        if (!parse_time(c.time_utc, c.date, sec)) {
          fail(path, pp + "/time_utc",
               "expected a UTC time \"yyyy-mm-ddThh:mm:ssZ\" or \"hh:mm:ss\", got \"" + c.time_utc +
                   "\"");
        }
        c.second_of_day = sec;
      }
    }
    out.push_back(c);
  }
  return out;
}

/** The claim's points in flight order, with their roles. */
struct Sequence {
  std::vector<const ClaimPoint*> pts;
  std::vector<std::string> roles;
  const ClaimPoint* midpoint = nullptr;  // FAI out-and-return: the claimed 2nd turnpoint
};

Sequence sequence(const Claim& c, const FlightType& ty) {
  Sequence s;
  auto need = [&](const std::vector<ClaimPoint>& v, std::size_t lo, std::size_t hi,
                  const char* what) {
    if (v.size() < lo || v.size() > hi) {
      throw core::InputError(
          core::where_json(c.path, std::string("/") + what),
          "type " + ty.code + " (" + model::json_name(ty.kind) + ") needs " +
              (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
              " " + what + " points, the claim has " + std::to_string(v.size()));
    }
  };
  const bool open = ty.kind == FlightKind::kOpenDistance;
  if (open) {
    need(c.endpoints, 2, 2, "endpoints");
    need(c.turnpoints, 1, 3, "turnpoints");
    need(c.closing, 0, 0, "closing");
  } else {
    need(c.closing, 2, 2, "closing");
    need(c.endpoints, 0, 0, "endpoints");
    if (ty.kind == FlightKind::kTriangle) need(c.turnpoints, 3, 3, "turnpoints");
    if (ty.kind == FlightKind::kOutAndReturn2) need(c.turnpoints, 2, 2, "turnpoints");
    if (ty.kind == FlightKind::kOutAndReturn1) need(c.turnpoints, 1, 2, "turnpoints");
  }
  const auto& ends = open ? c.endpoints : c.closing;
  s.pts.push_back(&ends[0]);
  s.roles.push_back(open ? "start" : "closing start");
  const std::size_t tps = ty.kind == FlightKind::kOutAndReturn1 ? 1 : c.turnpoints.size();
  for (std::size_t i = 0; i < tps; ++i) {
    s.pts.push_back(&c.turnpoints[i]);
    s.roles.push_back("TP" + std::to_string(i + 1));
  }
  if (ty.kind == FlightKind::kOutAndReturn1 && c.turnpoints.size() == 2) {
    s.midpoint = &c.turnpoints[1];
  }
  s.pts.push_back(&ends[1]);
  s.roles.push_back(open ? "finish" : "closing end");
  return s;
}

/** TrackQueries over the claimed points only: start, finish and closing are the claimed ones. */
class ClaimQueries final : public TrackQueries {
 public:
  ClaimQueries(std::vector<geo::LatLon> p, geo::EarthModel earth)
      : p_(std::move(p)), earth_(earth) {}
  std::int64_t size() const override { return static_cast<std::int64_t>(p_.size()); }
  geo::LatLon latlon(std::int64_t i) const override { return p_[static_cast<std::size_t>(i)]; }
  double distance_km(geo::LatLon a, geo::LatLon b) override {
    return geo::distance_km(earth_, a, b);
  }
  double distance_km(std::int64_t i, std::int64_t j) override {
    return distance_km(latlon(i), latlon(j));
  }
  std::pair<double, std::int64_t> furthest_before(std::int64_t t) override {
    return {distance_km(0, t), 0};
  }
  std::pair<double, std::int64_t> furthest_after(std::int64_t t) override {
    return {distance_km(t, size() - 1), size() - 1};
  }
  ClosingPair closing(std::int64_t, std::int64_t) override {
    return {distance_km(0, size() - 1), 0, size() - 1};
  }

 private:
  std::vector<geo::LatLon> p_;
  geo::EarthModel earth_;
};

/** For each claimed point its candidate fixes (index, offset in m; a timed point has at most
 *  one): the choice, one fix per point with candidates, that keeps the points in time order
 *  (indices non-decreasing) with the least sum of offsets, ties to the earlier fixes; -1 for a
 *  point without candidates. Where no choice keeps the order, each point's nearest candidate
 *  (the time-order check then fails). A first-pass-after-the-previous-point rule takes a
 *  fly-by within the tolerance for the closing point the pilot landed on. */
std::vector<std::int64_t> match_in_order(
    const std::vector<std::vector<std::pair<std::int64_t, double>>>& near) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<std::int64_t> out(near.size(), -1);
  // cost[k][c]: the least sum over points up to k with point k at its candidate c; from[k][c]:
  // the candidate of the previous point with candidates (-1: none before).
  std::vector<std::vector<double>> cost(near.size());
  std::vector<std::vector<std::int64_t>> from(near.size());
  std::size_t prev = near.size();  // the last point with candidates so far
  for (std::size_t k = 0; k < near.size(); ++k) {
    if (near[k].empty()) continue;
    cost[k].assign(near[k].size(), kNone);
    from[k].assign(near[k].size(), -1);
    std::size_t j = 0;  // candidates of `prev` at or before the current one's index
    double best = prev == near.size() ? 0 : kNone;
    std::int64_t best_at = -1;
    for (std::size_t c = 0; c < near[k].size(); ++c) {
      if (prev < near.size()) {
        for (; j < near[prev].size() && near[prev][j].first <= near[k][c].first; ++j) {
          if (cost[prev][j] < best) best = cost[prev][j], best_at = static_cast<std::int64_t>(j);
        }
      }
      if (best < kNone) {
        cost[k][c] = best + near[k][c].second;
        from[k][c] = best_at;
      }
    }
    prev = k;
  }
  if (prev == near.size()) return out;
  const auto least = std::min_element(cost[prev].begin(), cost[prev].end());
  if (*least == kNone) {
    for (std::size_t k = 0; k < near.size(); ++k) {
      const auto it =
          std::min_element(near[k].begin(), near[k].end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      if (it != near[k].end()) out[k] = it->first;
    }
    return out;
  }
  std::int64_t c = least - cost[prev].begin();
  for (std::size_t k = prev + 1; k-- > 0;) {
    if (near[k].empty()) continue;
    out[k] = near[k][static_cast<std::size_t>(c)].first;
    c = from[k][static_cast<std::size_t>(c)];
    if (c < 0) break;
  }
  return out;
}

}  // namespace

Claim parse_claim(std::string_view text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw core::InputError(path, std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object()) fail(path, "", "expected a claim object {type, turnpoints, ..., score}");
  Claim c;
  c.path = path;
  const auto t = j.find("type");
  if (t == j.end() || !t->is_string() || t->get<std::string>().empty()) {
    fail(path, "/type", "missing (expected a flight type code, e.g. \"fai_triangle\")");
  }
  c.type = t->get<std::string>();
  c.score = number(j, "score", path, "", 0, 1e6);
  if (j.contains("tolerance_m")) c.tolerance_m = number(j, "tolerance_m", path, "", 0, 10000);
  c.turnpoints = points(j, "turnpoints", path);
  c.closing = points(j, "closing", path);
  c.endpoints = points(j, "endpoints", path);
  return c;
}

Claim read_claim(const std::filesystem::path& path) {
  return parse_claim(core::read_file(path, kMaxClaimBytes), path.string());
}

model::XcClaim check_claim(const IgcFile& igc, const RuleSet& rules, const Claim& claim,
                           const model::XcScore& score) {
  const FlightType* ty = nullptr;
  for (const FlightType& t : rules.types) {
    if (t.code == claim.type) ty = &t;
  }
  if (!ty) {
    std::string known;
    for (const FlightType& t : rules.types) known += (known.empty() ? "" : ", ") + t.code;
    throw core::InputError(core::where_json(claim.path, "/type"),
                           "unknown type \"" + claim.type + "\" for rule set " + rules.name +
                               " (expected one of " + known + ")");
  }
  const Sequence seq = sequence(claim, *ty);
  // The scored flight, as the score found it (its take-off and landing fixes).
  const std::size_t fi = static_cast<std::size_t>(std::max(1, score.stats.flight) - 1);
  if (fi >= score.flights.size()) throw core::InputError(igc.path, "no such flight");
  const FlightSegment seg{static_cast<std::size_t>(score.flights[fi].takeoff.fix),
                          static_cast<std::size_t>(score.flights[fi].landing.fix)};
  const std::vector<geo::LatLon> track = scored_track(igc, seg, rules);
  const std::int64_t n = static_cast<std::int64_t>(track.size());
  bool has_gnss = false;
  for (std::size_t i = seg.first; i <= seg.last; ++i) has_gnss |= igc.fixes[i].gnss_alt_m != 0;
  auto fix_of = [&](std::int64_t local) {
    return igc.fixes[seg.first + static_cast<std::size_t>(local)];
  };
  const PointMaker model_point{igc, seg.first, has_gnss, track};
  auto offset_m = [&](const ClaimPoint& c, std::int64_t local) {
    return 1000 * geo::distance_km(rules.earth, {c.lat_deg, c.lon_deg},
                                   track[static_cast<std::size_t>(local)]);
  };

  model::XcClaim out;
  out.file = claim.path;
  out.type = claim.type;
  out.claimed_score = claim.score;
  out.tolerance_m = claim.tolerance_m;

  // 1. Each point on the track: a timed point at the fix of that second, the others among the
  // fixes within the tolerance (match_positions: in time order, nearest).
  std::vector<std::int64_t> matched(seq.pts.size(), -1);
  std::vector<std::vector<std::pair<std::int64_t, double>>> near(seq.pts.size());
  std::vector<std::string> problems(seq.pts.size());
  for (std::size_t k = 0; k < seq.pts.size(); ++k) {
    const ClaimPoint& c = *seq.pts[k];
    if (!c.second_of_day) {
      for (std::int64_t i = 0; i < n; ++i) {
        const double d = offset_m(c, i);
        if (d <= claim.tolerance_m) near[k].emplace_back(i, d);
      }
      continue;
    }
    std::int64_t want = *c.second_of_day;
    if (!c.date.empty() && !igc.date.empty() && c.date != igc.date) {
      // A flight past midnight: the next day's times are the date's times + 86400.
      if (fix_time_utc(igc.date, want + 86400).substr(0, 10) == c.date) {
        want += 86400;
      } else {
        problems[k] = "its date " + c.date + " is not the flight's date " + igc.date;
        continue;
      }
    }
    std::int64_t at = -1;
    for (std::int64_t i = 0; i < n && at < 0; ++i) {
      if (fix_of(i).t_s == want || (c.date.empty() && fix_of(i).t_s == want + 86400)) at = i;
    }
    if (at < 0) {
      problems[k] = "no fix at " + c.time_utc;
      continue;
    }
    matched[k] = at;
    if (offset_m(c, at) > claim.tolerance_m) {
      problems[k] = "the fix at " + c.time_utc + " (IGC line " +
                    std::to_string(model_point(at).igc_line) + ") is " +
                    format_fixed(offset_m(c, at), 0) + " m from the claimed position";
    } else {
      near[k] = {{at, offset_m(c, at)}};
    }
  }
  const std::vector<std::int64_t> by_position = match_in_order(near);
  std::string track_detail;
  bool on_track = true;
  double worst = 0;
  for (std::size_t k = 0; k < seq.pts.size(); ++k) {
    const ClaimPoint& c = *seq.pts[k];
    model::XcClaimPoint cp;
    cp.role = seq.roles[k];
    cp.lat = c.lat_deg;
    cp.lon = c.lon_deg;
    cp.time_utc = c.time_utc;
    cp.matched_by = c.second_of_day ? "time" : "position";
    if (c.second_of_day) {
      if (matched[k] >= 0) {
        cp.offset_m = offset_m(c, matched[k]);
        cp.fix = model_point(matched[k]);
        cp.matched = problems[k].empty();
      }
      if (!cp.matched) matched[k] = -1;
    } else if (by_position[k] >= 0) {
      matched[k] = by_position[k];
      cp.matched = true;
      cp.offset_m = offset_m(c, matched[k]);
      cp.fix = model_point(matched[k]);
    } else {
      std::int64_t nearest = 0;
      for (std::int64_t i = 1; i < n; ++i) {
        if (offset_m(c, i) < offset_m(c, nearest)) nearest = i;
      }
      cp.offset_m = offset_m(c, nearest);
      cp.fix = model_point(nearest);
      problems[k] = "the nearest fix (IGC line " + std::to_string(cp.fix.igc_line) + ", " +
                    cp.fix.time_utc + ") is " + format_fixed(cp.offset_m, 0) + " m away";
    }
    cp.offset_m = std::round(cp.offset_m * 10) / 10;
    if (matched[k] >= 0) {
      worst = std::max(worst, cp.offset_m);
    } else {
      on_track = false;
      track_detail += (track_detail.empty() ? "" : "; ") + cp.role + ": " + problems[k];
    }
    out.points.push_back(cp);
  }
  if (on_track) {
    track_detail = std::to_string(seq.pts.size()) + " points on the track, each within " +
                   format_fixed(claim.tolerance_m, 0) + " m of its fix (largest offset " +
                   format_fixed(worst, 1) + " m)";
  }
  out.checks.push_back({"on_track", on_track, track_detail});

  // 2. Time order.
  bool ordered = true;
  std::string order_detail;
  for (std::size_t k = 0; k < seq.pts.size(); ++k) {
    if (matched[k] < 0) continue;
    order_detail +=
        (order_detail.empty() ? "" : " <= ") + seq.roles[k] + " " + hms(fix_of(matched[k]).t_s);
    for (std::size_t j = 0; j < k; ++j) {
      if (matched[j] >= 0 && matched[j] > matched[k] && ordered) {
        ordered = false;
        order_detail = seq.roles[k] + " (" + hms(fix_of(matched[k]).t_s) + ") comes before " +
                       seq.roles[j] + " (" + hms(fix_of(matched[j]).t_s) + ")";
      }
    }
    if (!ordered) break;
  }
  if (!on_track && ordered) order_detail += " (points off the track not checked)";
  out.checks.push_back({"time_order", ordered, order_detail});

  // 3. The claim's own score, on the matched fixes (the claimed positions where unmatched).
  std::vector<geo::LatLon> pos;
  for (std::size_t k = 0; k < seq.pts.size(); ++k) {
    pos.push_back(matched[k] >= 0 ? track[static_cast<std::size_t>(matched[k])]
                                  : geo::LatLon{seq.pts[k]->lat_deg, seq.pts[k]->lon_deg});
  }
  const std::int64_t last = static_cast<std::int64_t>(pos.size()) - 1;
  std::vector<geo::LatLon> scored = pos;
  std::vector<std::int64_t> idx(pos.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<std::int64_t>(k);
  if (ty->kind == FlightKind::kOpenDistance) {
    // Fewer than 3 turnpoints: the last one repeated (a zero-length leg).
    while (scored.size() < 5) scored.insert(scored.end() - 1, scored[scored.size() - 2]);
    idx = {0, 1, std::min<std::int64_t>(2, last - 1), std::min<std::int64_t>(3, last - 1), last};
  }
  ClaimQueries q(scored, rules.earth);
  const std::int64_t e = q.size() - 1;
  CandidateScore c;
  switch (ty->kind) {
    case FlightKind::kOpenDistance:
      c = score_open(rules, *ty, q, 1, 2, 3);
      break;
    case FlightKind::kTriangle:
      c = score_triangle(rules, *ty, q, 1, 2, 3);
      break;
    case FlightKind::kOutAndReturn2:
      c = score_out_and_return2(rules, *ty, q, 1, 2);
      break;
    case FlightKind::kOutAndReturn1:
      c = score_out_and_return1(rules, *ty, q, 0, 1, 2);
      break;
  }
  const bool closed = ty->kind != FlightKind::kOpenDistance;
  c.start = 0;
  c.finish = e;
  if (closed) {
    c.closing_km = q.distance_km(0, e);
    c.closing_limit_km = closing_limit_km(rules, *ty, c.distance_km);
  }
  auto point_of = [&](std::int64_t i) {
    const std::size_t k = static_cast<std::size_t>(idx[static_cast<std::size_t>(i)]);
    if (matched[k] >= 0) return model_point(matched[k]);
    model::XcPoint p;
    p.lat = pos[k].lat_deg;
    p.lon = pos[k].lon_deg;
    p.fix = -1;
    p.time_utc = seq.pts[k]->time_utc;
    return p;
  };
  model::XcSolution sol = make_solution(rules, *ty, c, point_of);
  if (ty->kind == FlightKind::kOpenDistance && claim.turnpoints.size() < 3) {
    sol.turnpoints.resize(claim.turnpoints.size());
  }
  sol.status = model::XcStatus::kClaim;
  // Only a claim whose every point is a fix of the track scores this flight; scored at positions
  // off the track it may exceed the flight's proven optimum, so that score is kept apart.
  const bool all_matched =
      std::all_of(matched.begin(), matched.end(), [](std::int64_t m) { return m >= 0; });
  out.scored_from = all_matched ? "matched fixes" : "claimed positions";
  out.computed_score = c.valid && all_matched ? c.score : 0;
  out.position_score = c.valid && !all_matched ? c.score : 0;
  if (!c.valid) sol.score = 0;

  // 4. Leg and distance rules.
  if (ty->min_leg_fraction > 0 || ty->max_leg_fraction > 0) {
    std::string d = "shares of " + format_fixed(c.distance_km, 2) + " km:";
    bool ok = c.distance_km > 0;
    for (std::size_t i = 0; i < c.legs_km.size(); ++i) {
      d += (i ? ", " : " ") +
           format_fixed(c.distance_km > 0 ? 100 * c.legs_km[i] / c.distance_km : 0, 3) + "%";
      ok = ok && legs_within_fractions(*ty, {c.legs_km[i]}, c.distance_km);
    }
    d += " (each";
    if (ty->min_leg_fraction > 0)
      d += " at least " + format_fixed(100 * ty->min_leg_fraction, 3) + "%";
    if (ty->max_leg_fraction > 0)
      d += " at most " + format_fixed(100 * ty->max_leg_fraction, 3) + "%";
    out.checks.push_back({"legs", ok, d + ")"});
  }
  if (ty->min_distance_km > 0) {
    const bool ok = c.distance_km >= ty->min_distance_km;
    out.checks.push_back({"min_distance", ok,
                          format_fixed(c.distance_km, 2) + " km" + (ok ? " >= " : " < ") +
                              format_fixed(ty->min_distance_km, 2) + " km"});
  }
  if (closed) {
    const bool ok = c.closing_km <= c.closing_limit_km;
    out.checks.push_back({"closing", ok,
                          "gap " + format_fixed(c.closing_km, 3) + " km" + (ok ? " <= " : " > ") +
                              "limit " + format_fixed(c.closing_limit_km, 2) + " km"});
  }
  // 5. The claimed score.
  const bool rules_hold = c.valid;
  const bool score_ok = rules_hold && std::abs(claim.score - c.score) <= kScoreTolerance;
  out.checks.push_back(
      {"score", score_ok,
       "claimed " + format_fixed(claim.score, 2) +
           (all_matched ? ", computed from the matched fixes "
                        : ", at the claimed positions (not all on the track, so not a score of "
                          "this flight) ") +
           (rules_hold ? model::score_formula(sol) : std::string("0 (the type's rules fail)"))});
  sol.score = all_matched ? out.computed_score : out.position_score;
  out.solution = sol;
  model::fill_traits(score.rules, out.solution);

  // 6. The optimum.
  out.optimum_type = score.best.type;
  out.optimum_score = score.best.found ? score.best.score : 0;
  out.better_by = std::max(0.0, std::round((out.optimum_score - out.computed_score) * 100) / 100);
  for (const auto& s : score.solutions) {
    if (s.type == claim.type) {
      out.same_type_score = s.found ? s.score : 0;
      out.same_type_status = s.status;
    }
  }
  const double above = out.computed_score - out.optimum_score;
  if (!all_matched) {
    out.better_by = 0;
    out.optimum_detail =
        "not compared with the optimum: the claim is not on the track (its "
        "score at the claimed positions is not a score of this flight); the "
        "flight's proven optimum is " +
        (score.best.found ? score.best.name + " " + model::score_formula(score.best) + " points"
                          : std::string("no valid solution"));
  } else if (above > kScoreTolerance && score.status == model::XcStatus::kOptimal) {
    out.optimum_detail = "the claim, on the track, scores " + format_fixed(above, 2) +
                         " points above the proven optimum " + format_fixed(out.optimum_score, 2) +
                         ": a bug in the optimiser, please report it with the IGC and claim files";
  } else if (out.better_by <= kScoreTolerance) {
    out.optimum_detail = "no better solution: the claim equals the optimum (" +
                         format_fixed(out.optimum_score, 2) + " points, " +
                         model::json_name(score.status) + ")";
  } else {
    std::string where;
    for (std::size_t i = 0; i < score.best.turnpoints.size(); ++i) {
      const auto& p = score.best.turnpoints[i];
      where += (i ? ", " : "") + std::string("TP") + std::to_string(i + 1) + " " +
               p.time_utc.substr(std::min<std::size_t>(11, p.time_utc.size()), 8) + " (" +
               format_fixed(p.lat, 5) + ", " + format_fixed(p.lon, 5) + ")";
    }
    out.optimum_detail = "a better solution exists: " + score.best.name + " " +
                         model::score_formula(score.best) + " points, " +
                         format_fixed(out.better_by, 2) + " more than the claim; " + where;
    if (out.same_type_score > out.computed_score + kScoreTolerance) {
      out.optimum_detail += "; best " + ty->name + ": " + format_fixed(out.same_type_score, 2) +
                            " (" + model::json_name(out.same_type_status) + ")";
    }
  }
  out.valid = std::all_of(out.checks.begin(), out.checks.end(),
                          [](const model::XcClaimCheck& k) { return k.ok; });
  return out;
}

}  // namespace optiline::xc
