// Claim verification (claim.hpp; src/xc/README.md §Showing and verifying a score). The claim's own
// score comes from the same candidate formulas the solver proves optimal (candidate.hpp), evaluated
// on the claimed points through a TrackQueries whose start, finish and closing points are the
// claimed ones.
#include "xc/claim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "model/xc_arithmetic.hpp"
#include "xc/candidate.hpp"
#include "xc/claim_steps.hpp"
#include "xc/igc_parser.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

using claim_steps::FixIndex;

using nlohmann::json;

constexpr std::size_t kMaxClaimBytes = 1 << 20;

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
  const bool open = !model::is_closed(ty.kind);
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

/** The scored flight of a score: its fixes, its positions as scored and their model points
 *  (indices are local to the flight, 0 its take-off fix). */
class ScoredFlight {
 public:
  ScoredFlight(const IgcFile& igc, const RuleSet& rules, const model::XcScore& score)
      : igc_(igc),
        earth_(rules.earth),
        seg_(segment_of(igc, score)),
        track_(scored_track(igc, seg_, rules)),
        point_{igc, seg_.first, has_gnss(igc, seg_), track_} {}
  ScoredFlight(const ScoredFlight&) = delete;
  ScoredFlight& operator=(const ScoredFlight&) = delete;

  std::int64_t size() const { return static_cast<std::int64_t>(track_.size()); }
  geo::LatLon at(FixIndex i) const { return track_[i.at()]; }
  const Fix& fix(FixIndex i) const { return igc_.fixes[seg_.first + i.at()]; }
  model::XcPoint point(FixIndex i) const { return point_(i.value()); }
  const std::string& date() const { return igc_.date; }
  /** Claimed position to fix `i`, m. */
  double offset_m(const ClaimPoint& c, FixIndex i) const {
    return 1000 * geo::distance_km(earth_, {c.lat_deg, c.lon_deg}, at(i));
  }

 private:
  static FlightSegment segment_of(const IgcFile& igc, const model::XcScore& score) {
    const std::size_t fi = static_cast<std::size_t>(std::max(1, score.stats.flight) - 1);
    if (fi >= score.flights.size()) throw core::InputError(igc.path, "no such flight");
    return {static_cast<std::size_t>(score.flights[fi].takeoff.fix),
            static_cast<std::size_t>(score.flights[fi].landing.fix)};
  }
  static bool has_gnss(const IgcFile& igc, const FlightSegment& seg) {
    for (std::size_t i = seg.first; i <= seg.last; ++i) {
      if (igc.fixes[i].gnss_alt_m != 0) return true;
    }
    return false;
  }

  const IgcFile& igc_;
  geo::EarthModel earth_;
  FlightSegment seg_;
  std::vector<geo::LatLon> track_;
  PointMaker point_;
};

/** Where each claimed point may lie on the track, before the choice in time order. */
struct PointSearch {
  std::vector<FixIndex> timed;                ///< a timed point's fix (-1: none, or untimed)
  std::vector<claim_steps::Candidates> near;  ///< the fixes within the tolerance
  std::vector<std::string> problems;          ///< why a point has no fix ("" while it may have one)
};

/** A timed point's fix: the fix at its second (a date of the next day when the flight crosses
 *  midnight), and its offset; -1 with `problem` set when there is none. */
FixIndex timed_fix(const ScoredFlight& f, const ClaimPoint& c, std::string& problem) {
  std::int64_t want = *c.second_of_day;
  if (!c.date.empty() && !f.date().empty() && c.date != f.date()) {
    // A flight past midnight: the next day's times are the date's times + 86400.
    if (fix_time_utc(f.date(), want + 86400).substr(0, 10) != c.date) {
      problem = "its date " + c.date + " is not the flight's date " + f.date();
      return FixIndex(-1);
    }
    want += 86400;
  }
  for (FixIndex i(0); i.value() < f.size(); ++i) {
    if (f.fix(i).t_s == want || (c.date.empty() && f.fix(i).t_s == want + 86400)) return i;
  }
  problem = "no fix at " + c.time_utc;
  return FixIndex(-1);
}

/** Step 1a: a timed point at the fix of that second (within the tolerance of its position),
 *  an untimed one among every fix within the tolerance. */
PointSearch search_points(const ScoredFlight& f, const Sequence& seq, double tolerance_m) {
  const std::size_t n = seq.pts.size();
  PointSearch s{std::vector<FixIndex>(n, FixIndex(-1)), decltype(PointSearch::near)(n),
                std::vector<std::string>(n)};
  for (std::size_t k = 0; k < n; ++k) {
    const ClaimPoint& c = *seq.pts[k];
    if (!c.second_of_day) {
      for (FixIndex i(0); i.value() < f.size(); ++i) {
        const double d = f.offset_m(c, i);
        if (d <= tolerance_m) s.near[k].emplace_back(i, d);
      }
      continue;
    }
    const FixIndex at = timed_fix(f, c, s.problems[k]);
    if (at.value() < 0) continue;
    s.timed[k] = at;
    if (f.offset_m(c, at) > tolerance_m) {
      s.problems[k] = "the fix at " + c.time_utc + " (IGC line " +
                      std::to_string(f.point(at).igc_line) + ") is " +
                      format_fixed(f.offset_m(c, at), 0) + " m from the claimed position";
    } else {
      s.near[k] = {{at, f.offset_m(c, at)}};
    }
  }
  return s;
}

/** One claimed point as the result shows it, with fix `shown` (-1: none; an untimed point
 *  then shows its nearest fix and `problem` says how far it is). */
model::XcClaimPoint claim_point(const ScoredFlight& f, const ClaimPoint& c, const std::string& role,
                                FixIndex shown, std::string& problem) {
  model::XcClaimPoint cp;
  cp.role = role;
  cp.lat = c.lat_deg;
  cp.lon = c.lon_deg;
  cp.time_utc = c.time_utc;
  cp.matched_by = c.second_of_day ? "time" : "position";
  const bool nearest = shown.value() < 0 && !c.second_of_day;
  if (nearest) {
    shown = FixIndex(0);
    for (FixIndex i(1); i.value() < f.size(); ++i) {
      if (f.offset_m(c, i) < f.offset_m(c, shown)) shown = i;
    }
  }
  if (shown.value() >= 0) {
    cp.offset_m = f.offset_m(c, shown);
    cp.fix = f.point(shown);
  }
  if (nearest) {
    problem = "the nearest fix (IGC line " + std::to_string(cp.fix.igc_line) + ", " +
              cp.fix.time_utc + ") is " + format_fixed(cp.offset_m, 0) + " m away";
  }
  cp.offset_m = std::round(cp.offset_m * 10) / 10;
  return cp;
}

/** Step 1b: each point's fix (timed ones at their second, the others chosen in time order),
 *  the points as the result shows them and the "on_track" check; returns the matched fixes
 *  (-1: the point is not on the track). */
std::vector<FixIndex> place_points(const ScoredFlight& f, const Sequence& seq, double tolerance_m,
                                   model::XcClaim& out) {
  PointSearch s = search_points(f, seq, tolerance_m);
  const std::vector<FixIndex> by_position = claim_steps::match_in_order(s.near);
  std::vector<FixIndex> matched(seq.pts.size(), FixIndex(-1));
  bool on_track = true;
  std::string problems;
  double worst = 0;
  for (std::size_t k = 0; k < seq.pts.size(); ++k) {
    const ClaimPoint& c = *seq.pts[k];
    if (c.second_of_day) {
      if (s.problems[k].empty()) matched[k] = s.timed[k];
    } else {
      matched[k] = by_position[k];
    }
    // A timed point off its claimed position still shows its fix, unmatched.
    const FixIndex shown = c.second_of_day ? s.timed[k] : matched[k];
    model::XcClaimPoint cp = claim_point(f, c, seq.roles[k], shown, s.problems[k]);
    cp.matched = matched[k].value() >= 0;
    if (cp.matched) {
      worst = std::max(worst, cp.offset_m);
    } else {
      on_track = false;
      problems += (problems.empty() ? "" : "; ") + cp.role + ": " + s.problems[k];
    }
    out.points.push_back(cp);
  }
  out.checks.push_back(
      {"on_track", on_track,
       on_track ? std::to_string(seq.pts.size()) + " points on the track, each within " +
                      format_fixed(tolerance_m, 0) + " m of its fix (largest offset " +
                      format_fixed(worst, 1) + " m)"
                : problems});
  return matched;
}

/** The claim's candidate under its type: scored on the matched fixes (the claimed positions
 *  where unmatched), by the formulas the solver uses, with start, finish and closing the claimed
 *  ones. `slot` maps each candidate point to its claimed point (open distance repeats the last
 *  turnpoint when the claim has fewer than three: a zero-length leg). */
struct ClaimCandidate {
  CandidateScore c;
  std::vector<geo::LatLon> pos;   ///< each claimed point's position as scored
  std::vector<std::size_t> slot;  ///< candidate point -> claimed point
};

ClaimCandidate score_candidate(const RuleSet& rules, const FlightType& ty, const ScoredFlight& f,
                               const Sequence& seq, const std::vector<FixIndex>& matched) {
  ClaimCandidate cc;
  for (std::size_t k = 0; k < seq.pts.size(); ++k) {
    cc.pos.push_back(matched[k].value() >= 0
                         ? f.at(matched[k])
                         : geo::LatLon{seq.pts[k]->lat_deg, seq.pts[k]->lon_deg});
    cc.slot.push_back(k);
  }
  std::vector<geo::LatLon> scored = cc.pos;
  if (ty.kind == FlightKind::kOpenDistance) {
    const std::size_t last = cc.pos.size() - 1;
    while (scored.size() < 5) scored.insert(scored.end() - 1, scored[scored.size() - 2]);
    cc.slot = {0, 1, std::min<std::size_t>(2, last - 1), std::min<std::size_t>(3, last - 1), last};
  }
  ClaimQueries q(scored, rules.earth);
  switch (ty.kind) {
    case FlightKind::kOpenDistance:
      cc.c = score_open(rules, ty, q, 1, 2, 3);
      break;
    case FlightKind::kTriangle:
      cc.c = score_triangle(rules, ty, q, 1, 2, 3);
      break;
    case FlightKind::kOutAndReturn2:
      cc.c = score_out_and_return2(rules, ty, q, 1, 2);
      break;
    case FlightKind::kOutAndReturn1:
      cc.c = score_out_and_return1(rules, ty, q, 0, 1, 2);
      break;
  }
  cc.c.start = 0;
  cc.c.finish = q.size() - 1;
  if (model::is_closed(ty.kind)) {
    cc.c.closing_km = q.distance_km(0, q.size() - 1);
    cc.c.closing_limit_km = closing_limit_km(rules, ty, cc.c.distance_km);
  }
  return cc;
}

/** The claim as a solution of its type (status kClaim), its points the matched fixes or, off the
 *  track, the claimed positions. */
model::XcSolution claim_solution(const RuleSet& rules, const FlightType& ty, const Claim& claim,
                                 const ScoredFlight& f, const Sequence& seq,
                                 const std::vector<FixIndex>& matched, const ClaimCandidate& cc) {
  auto point_of = [&](std::int64_t i) {
    const std::size_t k = cc.slot[static_cast<std::size_t>(i)];
    if (matched[k].value() >= 0) return f.point(matched[k]);
    model::XcPoint p;
    p.lat = cc.pos[k].lat_deg;
    p.lon = cc.pos[k].lon_deg;
    p.fix = -1;
    p.time_utc = seq.pts[k]->time_utc;
    return p;
  };
  model::XcSolution sol = make_solution(rules, ty, cc.c, point_of);
  if (ty.kind == FlightKind::kOpenDistance && claim.turnpoints.size() < 3) {
    sol.turnpoints.resize(claim.turnpoints.size());
  }
  sol.status = model::XcStatus::kClaim;
  if (!cc.c.valid) sol.score = 0;
  return sol;
}

/** The claimed type in `rules`; an unknown code is an input error listing the known ones. */
const FlightType& claimed_type(const RuleSet& rules, const Claim& claim) {
  for (const FlightType& t : rules.types) {
    if (t.code == claim.type) return t;
  }
  std::string known;
  for (const FlightType& t : rules.types) known += (known.empty() ? "" : ", ") + t.code;
  throw core::InputError(core::where_json(claim.path, "/type"),
                         "unknown type \"" + claim.type + "\" for rule set " + rules.name +
                             " (expected one of " + known + ")");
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
  const FlightType& ty = claimed_type(rules, claim);
  const Sequence seq = sequence(claim, ty);
  const ScoredFlight flight(igc, rules, score);
  model::XcClaim out;
  out.file = claim.path;
  out.type = claim.type;
  out.claimed_score = claim.score;
  out.tolerance_m = claim.tolerance_m;
  // 1. Each point on the track; 2. in time order.
  const std::vector<FixIndex> matched = place_points(flight, seq, claim.tolerance_m, out);
  const bool all_matched =
      std::all_of(matched.begin(), matched.end(), [](FixIndex m) { return m.value() >= 0; });
  std::vector<std::int64_t> t_s(matched.size(), 0);
  for (std::size_t k = 0; k < matched.size(); ++k) {
    if (matched[k].value() >= 0) t_s[k] = flight.fix(matched[k]).t_s;
  }
  out.checks.push_back(claim_steps::time_order_check(seq.roles, matched, t_s, all_matched));
  // 3. The claim's own score. Only a claim whose every point is a fix of the track scores this
  // flight; scored at positions off the track it may exceed the flight's proven optimum, so that
  // score is kept apart.
  const ClaimCandidate cc = score_candidate(rules, ty, flight, seq, matched);
  model::XcSolution sol = claim_solution(rules, ty, claim, flight, seq, matched, cc);
  out.scored_from = all_matched ? "matched fixes" : "claimed positions";
  out.computed_score = cc.c.valid && all_matched ? cc.c.score : 0;
  out.position_score = cc.c.valid && !all_matched ? cc.c.score : 0;
  // 4. The type's rules; 5. the claimed score.
  for (model::XcClaimCheck& k : claim_steps::rule_checks(rules, ty, cc.c))
    out.checks.push_back(std::move(k));
  out.checks.push_back(
      claim_steps::score_check(claim.score, cc.c, all_matched, model::score_formula(sol)));
  sol.score = all_matched ? out.computed_score : out.position_score;
  out.solution = sol;
  model::fill_traits(score.rules, out.solution);
  // 6. The optimum.
  claim_steps::compare_with_optimum(score, ty.name, all_matched, out);
  out.valid = std::all_of(out.checks.begin(), out.checks.end(),
                          [](const model::XcClaimCheck& k) { return k.ok; });
  return out;
}

}  // namespace optiline::xc
