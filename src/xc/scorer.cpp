// The XC scorer facade (scorer.hpp): detects the flights, picks one, runs the exact solver
// (solver.hpp) under the rule set, and fills model::XcScore for the CLI, the report and the plates.
#include "xc/scorer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "core/errors.hpp"
#include "model/xc_traits.hpp"
#include "xc/box_tree.hpp"
#include "xc/flight_detect.hpp"
#include "xc/igc_parser.hpp"
#include "xc/score_option.hpp"
#include "xc/solver.hpp"

namespace optiline::xc {
namespace {

double round6(double v) noexcept { return std::round(v * 1e6) / 1e6; }

/** A coordinate at the rule set's position resolution (arc minutes), truncated toward zero as
 *  a reader that ignores the extra digits would see it; 0 keeps it. */
double scored_degrees(double deg, double resolution_min) noexcept {
  if (resolution_min <= 0) return deg;
  const double units = std::fabs(deg) * 60 / resolution_min;
  const double kept = std::floor(units + 1e-6) * resolution_min / 60;  // 1e-6: decimal noise
  return deg < 0 ? -kept : kept;
}

/** A solution of flight type `ty` with nothing in it yet. */
model::XcSolution solution_of_type(const FlightType& ty) {
  model::XcSolution s;
  s.type = ty.code;
  s.name = ty.name;
  s.multiplier = ty.multiplier;
  return s;
}

model::XcSolution to_solution(const RuleSet& rules, const FlightType& ty, const TypeSolution& ts,
                              const PointMaker& pm) {
  model::XcSolution s = ts.found ? make_solution(rules, ty, ts.best, pm) : solution_of_type(ty);
  s.found = ts.found;
  s.status = ts.status;
  s.upper_bound = ts.upper_bound;
  return s;
}

/** The rectangle tree over the scored track, root level first (for the search plate). */
std::vector<std::vector<model::XcBox>> tree_levels(const std::vector<geo::LatLon>& track,
                                                   std::size_t levels) {
  std::vector<std::vector<model::XcBox>> out;
  const std::int64_t n = static_cast<std::int64_t>(track.size());
  const std::int64_t leaves = partition_leaves(n);
  for (std::size_t lv = 0; lv < levels; ++lv) {
    const std::int64_t parts = std::int64_t{1} << lv;
    if (parts > leaves) break;
    std::vector<model::XcBox> level;
    for (std::int64_t k = parts; k < 2 * parts; ++k) {
      const auto [a, b] = partition_node(n, leaves, k);
      if (a > b) break;
      model::XcBox box{90, -90, 180, -180, a, b};
      for (std::int64_t i = a; i <= b; ++i) {
        box.lat_min = std::min(box.lat_min, track[i].lat_deg);
        box.lat_max = std::max(box.lat_max, track[i].lat_deg);
        box.lon_min = std::min(box.lon_min, track[i].lon_deg);
        box.lon_max = std::max(box.lon_max, track[i].lon_deg);
      }
      level.push_back(box);
    }
    out.push_back(std::move(level));
  }
  return out;
}

}  // namespace

model::XcPoint PointMaker::operator()(std::int64_t local) const {
  const Fix& f = igc.fixes[first + static_cast<std::size_t>(local)];
  model::XcPoint p;
  p.lat = scored[static_cast<std::size_t>(local)].lat_deg;
  p.lon = scored[static_cast<std::size_t>(local)].lon_deg;
  p.alt_m = use_gnss ? f.gnss_alt_m : f.pressure_alt_m;
  p.time_utc = fix_time_utc(igc.date, f.t_s);
  p.fix = local;
  p.igc_line = f.igc_line;
  return p;
}

model::XcSolution make_solution(const RuleSet& rules, const FlightType& ty, const CandidateScore& c,
                                const std::function<model::XcPoint(std::int64_t)>& point) {
  model::XcSolution s = solution_of_type(ty);
  s.found = c.valid;
  s.score = c.score;
  s.distance_km = c.distance_km;
  s.perimeter_km = c.distance_km;
  for (std::int64_t t : c.tp) s.turnpoints.push_back(point(t));
  // The measured (unrounded) legs, between the points each leg joins.
  auto d = [&](const model::XcPoint& a, const model::XcPoint& b) {
    return round6(geo::distance_km(rules.earth, {a.lat, a.lon}, {b.lat, b.lon}));
  };
  std::vector<double> measured;
  const auto& tp = s.turnpoints;
  if (ty.kind == FlightKind::kOpenDistance) {
    s.endpoints = {point(c.start), point(c.finish)};
    measured = {d(s.endpoints[0], tp[0]), d(tp[0], tp[1]), d(tp[1], tp[2]),
                d(tp[2], s.endpoints[1])};
  } else {
    s.closing_km = round6(c.closing_km);
    s.closing_limit_km = c.closing_limit_km;
    s.closing = {point(c.start), point(c.finish)};
    s.gap_km = round_to(c.closing_km, rules.leg_decimals);
    s.deducted_km = c.penalty_km;
    if (ty.kind == FlightKind::kTriangle) {
      measured = {d(tp[0], tp[1]), d(tp[1], tp[2]), d(tp[2], tp[0])};
    } else if (ty.kind == FlightKind::kOutAndReturn2) {
      measured = {d(tp[0], tp[1]), d(tp[0], tp[1])};
    }
  }
  if (ty.kind == FlightKind::kOutAndReturn1) {
    // The second turnpoint is the midpoint of start and finish, not a fix.
    model::XcPoint mid;
    mid.lat = c.mid.lat_deg;
    mid.lon = c.mid.lon_deg;
    mid.fix = -1;
    s.turnpoints.push_back(mid);
    measured = {d(s.turnpoints[0], mid), d(s.turnpoints[0], mid)};
  }
  s.scored_distance_km = round_to(c.distance_km - c.penalty_km, rules.final_decimals);
  // Legs as a share of the sum of scored legs (the perimeter of a triangle).
  double sum = 0;
  for (double l : c.legs_km) sum += l;
  for (std::size_t i = 0; i < c.legs_km.size(); ++i) {
    const double l = c.legs_km[i];
    s.legs.push_back(
        {l, sum > 0 ? model::percent_of(l / sum) : 0.0, i < measured.size() ? measured[i] : 0.0});
  }
  return s;
}

model::XcRulesInfo rules_info(const RuleSet& rules) {
  // XcRulesInfo's fields in order: name, version, earth model, source and its date, roundings.
  model::XcRulesInfo r{rules.name,        rules.version,      rules.earth,          rules.source,
                       rules.source_date, rules.leg_decimals, rules.final_decimals, {}};
  for (const FlightType& t : rules.types) {
    r.types.push_back({t.code, t.kind, t.multiplier, t.min_leg_fraction, t.max_leg_fraction,
                       t.min_distance_km, t.cylinder_radius_km, t.closing.fixed_km,
                       t.closing.relative, t.closing.free_km});
  }
  return r;
}

std::vector<geo::LatLon> scored_track(const IgcFile& igc, const FlightSegment& seg,
                                      const RuleSet& rules) {
  std::vector<geo::LatLon> track;
  track.reserve(seg.last - seg.first + 1);
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    track.push_back({scored_degrees(igc.fixes[i].lat_deg, rules.position_resolution_min),
                     scored_degrees(igc.fixes[i].lon_deg, rules.position_resolution_min)});
  }
  return track;
}

model::XcTrack flight_track(const IgcFile& igc, const FlightSegment& seg) {
  bool has_gnss = false, has_pressure = false;
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    has_gnss = has_gnss || igc.fixes[i].gnss_alt_m != 0;
    has_pressure = has_pressure || igc.fixes[i].pressure_alt_m != 0;
  }
  model::XcTrack t;
  const std::size_t n = seg.last - seg.first + 1;
  t.lat.reserve(n);
  t.lon.reserve(n);
  t.alt_m.reserve(n);
  t.t_s.reserve(n);
  t.alt_source = has_gnss ? model::XcAltitudeSource::kGnss : model::XcAltitudeSource::kPressure;
  const bool both = has_gnss && has_pressure;
  if (both) t.pressure_alt_m.reserve(n);
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    const Fix& f = igc.fixes[i];
    const auto local = static_cast<std::int64_t>(i - seg.first);
    t.lat.push_back(f.lat_deg);
    t.lon.push_back(f.lon_deg);
    t.alt_m.push_back(has_gnss ? f.gnss_alt_m : f.pressure_alt_m);
    t.t_s.push_back(f.t_s);
    if (has_gnss ? f.gnss_alt_outlier : f.pressure_alt_outlier) t.alt_outliers.push_back(local);
    if (both) {
      t.pressure_alt_m.push_back(f.pressure_alt_m);
      if (f.pressure_alt_outlier) t.pressure_alt_outliers.push_back(local);
    }
  }
  return t;
}

void reload_track(model::XcScore& score, const IgcFile& igc) {
  const auto differs = [&](const std::string& why) {
    return core::InputError(igc.path, "is not the file " + score.file + " was scored from (" + why +
                                          "): its track cannot be added to the score");
  };
  const int k = score.stats.flight - 1;
  if (k < 0 || static_cast<std::size_t>(k) >= score.flights.size()) {
    throw core::InputError(score.file, "the score names no scored flight to take the track of");
  }
  const model::XcDetectedFlight& fl = score.flights[static_cast<std::size_t>(k)];
  if (fl.takeoff.fix < 0 || fl.landing.fix < fl.takeoff.fix ||
      static_cast<std::size_t>(fl.landing.fix) >= igc.fixes.size()) {
    throw differs("it has " + std::to_string(igc.fixes.size()) + " usable fixes");
  }
  const FlightSegment seg{static_cast<std::size_t>(fl.takeoff.fix),
                          static_cast<std::size_t>(fl.landing.fix), fl.ground_travel};
  if (igc.fixes[seg.first].igc_line != fl.takeoff.igc_line ||
      igc.fixes[seg.last].igc_line != fl.landing.igc_line ||
      static_cast<std::int64_t>(seg.last - seg.first + 1) != score.stats.fixes ||
      fix_time_utc(igc.date, igc.fixes[seg.first].t_s) != fl.takeoff.time_utc) {
    throw differs("the scored flight's take-off, landing or fixes differ");
  }
  score.track = flight_track(igc, seg);
}

namespace {

/** The best climb of flight `seg`: the greatest altitude gain over the time from a fix to the
 *  first fix at least 20 s later, divided by that time, m/s (XContest and XCTrack average climb
 *  over 10 to 30 s; one fix step when fixes are sparser). */
double max_climb_mps(const IgcFile& igc, const FlightSegment& seg, bool gnss) {
  constexpr std::int64_t kClimbWindowS = 20;
  const auto alt = [&](std::size_t i) {
    return gnss ? igc.fixes[i].gnss_alt_m : igc.fixes[i].pressure_alt_m;
  };
  double best = 0;
  for (std::size_t a = seg.first, b = seg.first; a <= seg.last; ++a) {
    b = std::max(b, a);
    while (b < seg.last && igc.fixes[b].t_s - igc.fixes[a].t_s < kClimbWindowS) ++b;
    const auto dt = static_cast<double>(igc.fixes[b].t_s - igc.fixes[a].t_s);
    if (dt > 0 && igc.fixes[b].t_s - igc.fixes[a].t_s >= kClimbWindowS) {
      best = std::max(best, (alt(b) - alt(a)) / dt);
    }
  }
  return std::round(best * 100) / 100;
}

/** --flight best: every flight scored, the highest best score kept (ties: the earlier). */
model::XcScore score_best_flight(const IgcFile& igc, const RuleSet& rules,
                                 const ScoreOptions& options, std::size_t flights) {
  ScoreOptions one = options;
  one.best_flight = false;
  std::optional<model::XcScore> best;
  for (std::size_t k = 0; k < flights; ++k) {
    one.flight = k;
    model::XcScore s = score_flight(igc, rules, one);
    if (!best || s.best.score > best->best.score) best = std::move(s);
  }
  best->diagnostics.push_back({0, model::XcSeverity::kInfo,
                               "best flight: every flight scored, flight " +
                                   std::to_string(best->stats.flight) + " scores the most (" +
                                   core::format_fixed(best->best.score, 2) + " points)"});
  return std::move(*best);
}

}  // namespace

namespace {

/** Milliseconds since the last call (the first: since construction). */
class Lap {
 public:
  double operator()() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/** The index of the flight to score: ScoreOptions::flight, else the detector's default. */
std::size_t chosen_flight(const IgcFile& igc, const FlightDetection& detected,
                          const ScoreOptions& options) {
  const std::size_t fi = options.flight.value_or(detected.default_flight);
  if (fi >= detected.flights.size()) {
    throw OptionError(ScoreOption::kFlight,
                      "flight " + std::to_string(fi + 1) + " does not exist (" + igc.path +
                          " has " + std::to_string(detected.flights.size()) + " flights)");
  }
  return fi;
}

/** Whether flight `seg` records GNSS altitude (else its altitudes are the pressure ones). */
bool records_gnss(const IgcFile& igc, const FlightSegment& seg) {
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    if (igc.fixes[i].gnss_alt_m != 0) return true;
  }
  return false;
}

/** A score with what the file and the rule set say: header, rules, the file's and the
 *  detector's diagnostics in line order. */
model::XcScore score_header(const IgcFile& igc, const RuleSet& rules,
                            const FlightDetection& detected) {
  model::XcScore out;
  out.version = OPTILINE_VERSION;
  out.file = igc.path;
  out.pilot = igc.pilot;
  out.glider = igc.glider;
  out.date = igc.date;
  out.site = igc.site;
  out.g_record = igc.g_record;
  out.rules = rules_info(rules);
  out.diagnostics = igc.diagnostics;
  merge_in_line_order(out.diagnostics, detected.diagnostics);
  out.utc_offset_min = igc.utc_offset_min;
  return out;
}

SolverOptions solver_options(const ScoreOptions& options) {
  SolverOptions so;
  so.max_time_s = options.max_time_s;
  so.max_nodes = options.max_nodes;
  so.max_queue_bytes = options.max_memory_mb << 20;
  so.trace = options.trace_search;
  so.prove_all_types = options.prove_all_types;
  so.trace_max_nodes = options.trace_max_nodes;
  return so;
}

/** Every type's solution, the best of them (ties: the first type), the status and bound. */
void fill_solutions(model::XcScore& out, const RuleSet& rules, const SolverResult& res,
                    const PointMaker& pm) {
  std::size_t best = rules.types.size();
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    out.solutions.push_back(to_solution(rules, rules.types[t], res.types[t], pm));
    if (res.types[t].found &&
        (best == rules.types.size() || res.types[t].best.score > res.types[best].best.score)) {
      best = t;
    }
  }
  if (best < rules.types.size()) {
    out.best = out.solutions[best];
  } else {
    out.best.type = "none";
    out.best.name = "no valid flight";
    out.best.status = res.status;
    out.best.upper_bound = res.upper_bound;
  }
  out.status = res.status == SolveStatus::kLimit ? SolveStatus::kLimit : SolveStatus::kOptimal;
  out.upper_bound = res.upper_bound;
  out.solver_ms = res.solve_ms;
  out.nodes = res.nodes;
  if (res.status == SolveStatus::kLimit) {
    out.diagnostics.push_back({0, model::XcSeverity::kWarning,
                               "search stopped at a limit after " + std::to_string(res.nodes) +
                                   " nodes: the best score may be below the upper bound " +
                                   std::to_string(res.upper_bound)});
  }
}

/** The statistics of the scored flight `fi` (of `flights`), positions `track` as scored. */
model::XcFlightStats flight_stats(const IgcFile& igc, const RuleSet& rules,
                                  const FlightSegment& seg, const std::vector<geo::LatLon>& track,
                                  const PointMaker& pm, std::size_t fi, std::size_t flights) {
  model::XcFlightStats st;
  st.takeoff = pm(0);
  st.landing = pm(static_cast<std::int64_t>(track.size()) - 1);
  st.duration_s = static_cast<double>(igc.fixes[seg.last].t_s - igc.fixes[seg.first].t_s);
  st.max_alt_m = -1e9;
  st.min_alt_m = 1e9;
  double length = 0;
  // On the sphere each fix's latitude cosine is taken once, not once for each of its two steps
  // (the same distances: sphere_distance_km's own expression).
  const bool sphere = rules.earth == geo::EarthModel::kFaiSphere;
  double before = std::cos(track.front().lat_deg * geo::kRadPerDeg);
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    const double alt = pm.use_gnss ? igc.fixes[i].gnss_alt_m : igc.fixes[i].pressure_alt_m;
    st.max_alt_m = std::max(st.max_alt_m, alt);
    st.min_alt_m = std::min(st.min_alt_m, alt);
    if (i == seg.first) continue;
    const geo::LatLon& a = track[i - 1 - seg.first];
    const geo::LatLon& b = track[i - seg.first];
    if (sphere) {
      const double here = std::cos(b.lat_deg * geo::kRadPerDeg);
      length += geo::sphere_distance_km(a, b, before, here);
      before = here;
    } else {
      length += geo::distance_km(rules.earth, a, b);
    }
  }
  st.track_length_km = std::round(length * 1000) / 1000;
  st.max_climb_mps = max_climb_mps(igc, seg, pm.use_gnss);
  st.fixes = static_cast<std::int64_t>(track.size());
  st.flight = static_cast<int>(fi + 1);
  st.flights = static_cast<int>(flights);
  return st;
}

/** Every detected flight (the scored one, number fi + 1, marked) and every movement that is no
 *  flight, with their take-off and landing fixes as the file has them. */
void fill_detected(model::XcScore& out, const IgcFile& igc, const FlightDetection& detected,
                   std::size_t fi, bool has_gnss) {
  auto file_point = [&](std::size_t i) {
    const Fix& f = igc.fixes[i];
    return model::XcPoint{f.lat_deg,
                          f.lon_deg,
                          has_gnss ? f.gnss_alt_m : f.pressure_alt_m,
                          fix_time_utc(igc.date, f.t_s),
                          static_cast<std::int64_t>(i),
                          f.igc_line};
  };
  auto detected_flight = [&](const FlightSegment& g, int number, bool scored) {
    return model::XcDetectedFlight{
        number,
        file_point(g.first),
        file_point(g.last),
        static_cast<double>(igc.fixes[g.last].t_s - igc.fixes[g.first].t_s),
        static_cast<std::int64_t>(g.last - g.first + 1),
        std::round(segment_extent_km(igc.fixes, g.first, g.last) * 1000) / 1000,
        g.ground_travel,
        scored,
        g.ride_up,
        g.reason};
  };
  for (std::size_t k = 0; k < detected.flights.size(); ++k) {
    out.flights.push_back(detected_flight(detected.flights[k], static_cast<int>(k + 1), k == fi));
  }
  for (const FlightSegment& g : detected.not_flights) {
    out.not_flights.push_back(detected_flight(g, 0, false));
  }
}

/** The search record: the first levels of the rectangle tree, sampled nodes, bound history. */
model::XcSearchTrace search_trace(const std::vector<geo::LatLon>& track, const SolverResult& res,
                                  const ScoreOptions& options) {
  model::XcSearchTrace trace;
  trace.tree_levels = tree_levels(track, options.trace_tree_levels);
  trace.nodes = res.trace_nodes;
  trace.bound_history = res.bound_history;
  return trace;
}

}  // namespace

model::XcScore score_flight(const IgcFile& igc, const RuleSet& rules, const ScoreOptions& options) {
  if (igc.fixes.empty()) throw core::InputError(igc.path, "no flight to score");
  ScoreTimings timings;
  Lap lap;
  const FlightDetection detected = detect_flights(igc);
  timings.detect_ms = lap();
  if (options.best_flight) return score_best_flight(igc, rules, options, detected.flights.size());
  const std::size_t fi = chosen_flight(igc, detected, options);
  const FlightSegment seg = detected.flights[fi];
  const std::vector<geo::LatLon> track = scored_track(igc, seg, rules);
  const PointMaker pm{igc, seg.first, records_gnss(igc, seg), track};
  model::XcScore out = score_header(igc, rules, detected);

  Solver solver(track, rules);
  timings.tree_ms = lap();
  const SolverResult res = solver.solve(solver_options(options));
  timings.bounds_ms = res.bounds_ms;
  timings.seed_ms = res.seed_ms;
  timings.search_ms = lap() - res.bounds_ms - res.seed_ms;

  fill_solutions(out, rules, res, pm);
  if (detected.flights.size() > 1) {
    out.diagnostics.push_back({0, model::XcSeverity::kInfo,
                               "scored flight " + std::to_string(fi + 1) + " of " +
                                   std::to_string(detected.flights.size())});
  }
  out.stats = flight_stats(igc, rules, seg, track, pm, fi, detected.flights.size());
  fill_detected(out, igc, detected, fi, pm.use_gnss);
  if (options.keep_track) out.track = flight_track(igc, seg);
  if (options.trace_search) out.search = search_trace(track, res, options);
  model::fill_traits(out);
  timings.results_ms = lap();
  if (options.timings) *options.timings = timings;
  return out;
}

}  // namespace optiline::xc
