#pragma once
/** The XC scorer's result (src/xc/README.md §Score result): what the scorer writes and the renderer
 *  reads. */
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/earth_model.hpp"
#include "model/json.hpp"
#include "model/xc_airspace.hpp"
#include "model/xc_terrain.hpp"

namespace optiline::model {

/** How a search ended (XCSoar's solver status): kOptimal proven, kLimit stopped at a limit with
 *  the bound still above the best, kNoSolution nothing valid exists, kDominated this type was
 *  proven only unable to beat the overall best, kClaim a pilot's claimed solution re-scored (not
 *  searched). Written as optimal | limit | none | dominated | claim. */
enum class XcStatus { kOptimal, kLimit, kNoSolution, kDominated, kClaim };
OPTILINE_JSON_ENUM(XcStatus, {{XcStatus::kOptimal, "optimal"},
                              {XcStatus::kLimit, "limit"},
                              {XcStatus::kNoSolution, "none"},
                              {XcStatus::kDominated, "dominated"},
                              {XcStatus::kClaim, "claim"}})

/** The geometry of a flight type, which decides the search family and the score formula;
 *  written as in rule files (open_distance | triangle | out_and_return_1 | out_and_return_2). */
enum class XcFlightKind {
  kOpenDistance,   ///< start, up to 3 turnpoints, finish (free flight / distance 3 points)
  kTriangle,       ///< 3 turnpoints, closed by a start/finish pair (flat or FAI)
  kOutAndReturn1,  ///< FAI: start, 1 turnpoint, finish near start; 2nd TP = mid(start, finish)
  kOutAndReturn2,  ///< UK XC League / FAI: 2 turnpoints there and back, closed
};
OPTILINE_JSON_ENUM(XcFlightKind, {{XcFlightKind::kOpenDistance, "open_distance"},
                                  {XcFlightKind::kTriangle, "triangle"},
                                  {XcFlightKind::kOutAndReturn1, "out_and_return_1"},
                                  {XcFlightKind::kOutAndReturn2, "out_and_return_2"}})

/** Whether a kind is closed by a start/finish pair (every kind but open distance): the one
 *  place this is decided, asked by the rule reader, the claim check and fill_traits. */
constexpr bool is_closed(XcFlightKind kind) noexcept { return kind != XcFlightKind::kOpenDistance; }

/** Which altitude a track holds: the GNSS altitude, or the pressure altitude when a logger
 *  records no GNSS altitude. */
enum class XcAltitudeSource { kGnss, kPressure };
OPTILINE_JSON_ENUM(XcAltitudeSource,
                   {{XcAltitudeSource::kGnss, "gnss"}, {XcAltitudeSource::kPressure, "pressure"}})

/** Severity of a diagnostic: info | warning. */
enum class XcSeverity { kInfo, kWarning };
OPTILINE_JSON_ENUM(XcSeverity, {{XcSeverity::kInfo, "info"}, {XcSeverity::kWarning, "warning"}})

/** What the branch and bound did with a node: expanded | pruned | solution. */
enum class XcNodeOutcome { kExpanded, kPruned, kSolution };
OPTILINE_JSON_ENUM(XcNodeOutcome, {{XcNodeOutcome::kExpanded, "expanded"},
                                   {XcNodeOutcome::kPruned, "pruned"},
                                   {XcNodeOutcome::kSolution, "solution"}})

/** A fix used by a solution (turnpoint, closing point, start or finish). */
struct XcPoint {
  double lat = 0, lon = 0;    ///< degrees (WGS84)
  double alt_m = 0;           ///< GNSS altitude (pressure altitude if GNSS absent), m
  std::string time_utc;       ///< ISO 8601, e.g. 2022-07-16T12:34:56Z
  std::int64_t fix = 0;       ///< index into the usable fixes of the scored flight
  std::int64_t igc_line = 0;  ///< 1-based line number in the IGC file
};
OPTILINE_JSON_TYPE(XcPoint, lat, lon, alt_m, time_utc, fix, igc_line)

/** One leg of a solution. */
struct XcLeg {
  double km = 0;           ///< leg length as scored (rounded per the rule set), km
  double percent = 0;      ///< share of the perimeter (triangles) or of the distance, %
  double measured_km = 0;  ///< distance between its points under the earth model, before
                           ///< rounding and cylinder reductions, km (0 in older files)
};
OPTILINE_JSON_TYPE(XcLeg, km, percent, measured_km)

/** The best solution of one flight type under one rule set. */
struct XcSolution {
  std::string type;    ///< code from the rule file, e.g. free_flight, flat_triangle, fai_triangle
  std::string name;    ///< display name from the rule file, e.g. "FAI Triangle"
  bool found = false;  ///< false when no valid solution of this type exists
  double score = 0;    ///< points
  double distance_km = 0;  ///< sum of the scored legs (the perimeter of a closed type), km;
                           ///< kept for older readers: the same value as perimeter_km
  double multiplier = 1;
  double closing_km = 0;          ///< closing gap, km (0 for open types), to 1e-6 km
  double closing_limit_km = 0;    ///< largest gap the rule allows for this solution, km
  double perimeter_km = 0;        ///< sum of the scored legs, km (open types: the distance)
  double gap_km = 0;              ///< closing gap at the rule set's leg rounding, km
  double deducted_km = 0;         ///< part of the gap deducted (0 when the gap is free), km
  double scored_distance_km = 0;  ///< perimeter_km - deducted_km: what the multiplier applies
                                  ///< to, km
  std::vector<XcLeg> legs;
  std::vector<XcPoint> turnpoints;
  std::vector<XcPoint> closing;    ///< the two closing points (triangles, out-and-return)
  std::vector<XcPoint> endpoints;  ///< start and finish (open distance types)
  XcStatus status = XcStatus::kNoSolution;
  double upper_bound = 0;  ///< proven upper bound on this type's score
  // The rule's traits, so a renderer never re-derives them from the type code. Not written:
  // the file carries each rule once (XcRulesInfo::types); model::fill_traits (xc_traits.hpp)
  // sets them in the scorer and in every reader.
  XcFlightKind kind = XcFlightKind::kOpenDistance;  ///< geometry of the type
  bool closed = false;  ///< closed by a start/finish pair (triangles, out-and-return)
  double min_leg_percent =
      0;  ///< the rule: shortest leg >= this share of the distance, % (0: none)
  double max_leg_percent = 0;       ///< the rule: longest leg <= this share, % (0: none)
  double shortest_leg_percent = 0;  ///< this solution's shortest leg share, % (0: not found)
  double longest_leg_percent = 0;   ///< this solution's longest leg share, % (0: not found)
};
OPTILINE_JSON_TYPE(XcSolution, type, name, found, score, distance_km, multiplier, closing_km,
                   closing_limit_km, perimeter_km, gap_km, deducted_km, scored_distance_km, legs,
                   turnpoints, closing, endpoints, status, upper_bound)

/** One flight type's rule as applied (for the verification box): copied from the rule file. */
struct XcTypeRule {
  std::string type;  ///< flight type code, as XcSolution::type
  XcFlightKind kind = XcFlightKind::kOpenDistance;
  double multiplier = 1;
  double min_leg_fraction = 0;    ///< shortest leg >= this share of the distance (0: none)
  double max_leg_fraction = 0;    ///< longest leg <= this share (0: none)
  double min_distance_km = 0;     ///< below this the type scores nothing, km
  double cylinder_radius_km = 0;  ///< turnpoint cylinder radius deducted from legs, km
  double closing_fixed_km = 0;    ///< gap always accepted, km
  double closing_relative = 0;    ///< gap accepted as a fraction of the distance
  double closing_free_km = 0;     ///< gap not deducted, km
};
OPTILINE_JSON_TYPE(XcTypeRule, type, kind, multiplier, min_leg_fraction, max_leg_fraction,
                   min_distance_km, cylinder_radius_km, closing_fixed_km, closing_relative,
                   closing_free_km)

/** The rule set that scored the flight. */
struct XcRulesInfo {
  std::string name, version;
  EarthModel earth_model = EarthModel::kFaiSphere;  ///< what the distances are measured on
  std::string source, source_date;
  int leg_decimals = 2;           ///< each leg and a deducted gap rounded to this many decimals
  int final_decimals = 2;         ///< distance and score rounded to this many decimals
  std::vector<XcTypeRule> types;  ///< empty in files written before these fields existed
};
OPTILINE_JSON_TYPE(XcRulesInfo, name, version, earth_model, source, source_date, leg_decimals,
                   final_decimals, types)

/** Flight statistics of the scored flight segment. */
struct XcFlightStats {
  XcPoint takeoff, landing;
  double duration_s = 0;
  double max_alt_m = 0;
  double min_alt_m = 0;
  double max_climb_mps =
      0;  ///< best climb, averaged over 20 s (or one fix interval if longer), m/s
  double track_length_km = 0;
  std::int64_t fixes = 0;  ///< usable fixes in the scored flight
  int flight = 1;          ///< 1-based index of the scored flight among those detected
  int flights = 1;         ///< flights detected in the file
};
OPTILINE_JSON_TYPE(XcFlightStats, takeoff, landing, duration_s, max_alt_m, min_alt_m, max_climb_mps,
                   track_length_km, fixes, flight, flights)

/** One flight detected in the file (every one is listed; one is scored). */
struct XcDetectedFlight {
  int flight = 1;          ///< 1-based index among the detected flights
  XcPoint takeoff;         ///< take-off fix (fix: index into the file's usable fixes)
  XcPoint landing;         ///< landing fix (fix: as above)
  double duration_s = 0;   ///< s
  std::int64_t fixes = 0;  ///< usable fixes in it
  double extent_km = 0;    ///< greatest distance between two of its fixes (the default pick), km
  bool ground_travel = false;  ///< only car-ride-like movement was found (kept as a flight)
  bool scored = false;         ///< the flight this score is for
  bool ride_up = false;        ///< a climb without lift (cable car, car up a road): not a flight
  std::string reason = {};     ///< why it counts as a flight or not, in words
};
OPTILINE_JSON_TYPE(XcDetectedFlight, flight, takeoff, landing, duration_s, fixes, extent_km,
                   ground_travel, scored, ride_up, reason)

/** A parser or scorer diagnostic (line 0: not tied to a line). */
struct XcDiagnostic {
  std::int64_t line = 0;
  XcSeverity severity = XcSeverity::kInfo;
  std::string message;
};
OPTILINE_JSON_TYPE(XcDiagnostic, line, severity, message)

/** The scored flight's track, column-wise (for plates). */
struct XcTrack {
  std::vector<double> lat, lon;   ///< degrees
  std::vector<double> alt_m;      ///< m, GNSS altitude (pressure altitude where the file has no
                                  ///< GNSS altitude: see alt_source); outliers interpolated
  std::vector<std::int64_t> t_s;  ///< seconds since 00:00 UTC of the flight date (may pass 86400)
  XcAltitudeSource alt_source = XcAltitudeSource::kGnss;  ///< what alt_m holds
  std::vector<double> pressure_alt_m;  ///< m, pressure altitude beside GNSS alt_m when the file
                                       ///< records both (empty otherwise); outliers interpolated
  std::vector<std::int64_t> alt_outliers;           ///< indices whose alt_m was an outlier
  std::vector<std::int64_t> pressure_alt_outliers;  ///< indices whose pressure_alt_m was one
  std::vector<std::optional<double>> ground_m;      ///< m, terrain height under each fix, to
                                                    ///< 0.1 m (null: unknown there; empty
                                                    ///< without --terrain)
};
OPTILINE_JSON_TYPE(XcTrack, lat, lon, alt_m, t_s, alt_source, pressure_alt_m, alt_outliers,
                   pressure_alt_outliers, ground_m)

/** A lat/lon rectangle (one node of the bounding-rectangle tree or one box of a B&B node). */
struct XcBox {
  double lat_min = 0, lat_max = 0, lon_min = 0, lon_max = 0;  ///< degrees
  std::int64_t first = 0, last = 0;  ///< fix index range it bounds (inclusive)
};
OPTILINE_JSON_TYPE(XcBox, lat_min, lat_max, lon_min, lon_max, first, last)

/** One branch-and-bound node: the boxes of its turnpoint ranges, its bound and its fate. */
struct XcSearchNode {
  std::string type;          ///< flight type it was bounding
  std::vector<XcBox> boxes;  ///< one per turnpoint range
  double bound = 0;          ///< upper bound on the score inside this node
  XcNodeOutcome outcome = XcNodeOutcome::kExpanded;
};
OPTILINE_JSON_TYPE(XcSearchNode, type, boxes, bound, outcome)

/** Bound vs incumbent over the search (one sample per so many nodes). */
struct XcBoundSample {
  std::int64_t node = 0;
  double upper_bound = 0, incumbent = 0;
};
OPTILINE_JSON_TYPE(XcBoundSample, node, upper_bound, incumbent)

/** The record of the search for the renderer (a bounded sample, not every node). */
struct XcSearchTrace {
  std::vector<std::vector<XcBox>> tree_levels;  ///< bounding-rectangle tree, root level first
  std::vector<XcSearchNode> nodes;              ///< expanded and pruned B&B nodes (sampled)
  std::vector<XcBoundSample> bound_history;
};
OPTILINE_JSON_TYPE(XcSearchTrace, tree_levels, nodes, bound_history)

/** One check of a claim (src/xc/README.md §Showing and verifying a score) and its outcome. */
struct XcClaimCheck {
  std::string check;  ///< on_track | time_order | closing | legs | min_distance | score | ...
  bool ok = false;
  std::string detail;  ///< the figures behind the outcome, in words
};
OPTILINE_JSON_TYPE(XcClaimCheck, check, ok, detail)

/** One point of a claim and the fix it was matched to. */
struct XcClaimPoint {
  std::string role;         ///< start | finish | closing start | closing end | TP1 ...
  double lat = 0, lon = 0;  ///< as claimed, degrees
  std::string time_utc;     ///< as claimed (empty: matched by position)
  bool matched = false;     ///< a fix was found (at that time, or within the tolerance)
  std::string matched_by;   ///< time | position | midpoint (FAI out-and-return 2nd TP)
  XcPoint fix;              ///< the fix it stands for (when matched)
  double offset_m = 0;      ///< claimed position to the fix, m
};
OPTILINE_JSON_TYPE(XcClaimPoint, role, lat, lon, time_utc, matched, matched_by, fix, offset_m)

/** A verified claim: what the pilot submitted, each check, the claim's own score, and the
 *  optimum it is compared with. */
struct XcClaim {
  std::string file;          ///< claim file
  std::string type;          ///< claimed flight type code
  double claimed_score = 0;  ///< points, as claimed
  double tolerance_m = 0;    ///< largest claimed-position to fix distance accepted, m
  bool valid = false;        ///< every check passed, the claimed score included
  std::vector<XcClaimCheck> checks;
  std::vector<XcClaimPoint> points;
  XcSolution solution;         ///< the claim as scored under the rules (found: rules hold)
  double computed_score = 0;   ///< the claim's own score from the fixes its points matched
                               ///< (0: the rules fail, or a point is not on the track)
  double position_score = 0;   ///< the claim scored at its claimed positions where a point is
                               ///< not on the track (0: every point matched a fix); not a score
                               ///< of this flight, so never compared with its optimum
  std::string scored_from;     ///< matched fixes | claimed positions
  std::string optimum_type;    ///< the flight's best type (XcScore::best)
  double optimum_score = 0;    ///< points
  double better_by = 0;        ///< optimum_score - computed_score (0: the claim is optimal)
  double same_type_score = 0;  ///< the claimed type's best score found
  XcStatus same_type_status = XcStatus::kNoSolution;  ///< its status (optimal, dominated, ...)
  std::string optimum_detail;                         ///< where a better solution lies, in words
};
OPTILINE_JSON_TYPE(XcClaim, file, type, claimed_score, tolerance_m, valid, checks, points, solution,
                   computed_score, position_score, scored_from, optimum_type, optimum_score,
                   better_by, same_type_score, same_type_status, optimum_detail)

/** The whole score, format "optiline-xc-score/1". */
struct XcScore {
  std::string format = "optiline-xc-score/1";
  std::string version;              ///< optiline version that wrote it
  std::string file;                 ///< IGC file scored
  std::string pilot, glider, date;  ///< from the IGC header (date ISO yyyy-mm-dd)
  std::string site;                 ///< take-off site name from HFSITSITE (empty: none given)
  std::string g_record;             ///< absent | present, not verified
  XcRulesInfo rules;
  XcSolution best;
  std::vector<XcSolution> solutions;     ///< one per flight type of the rule set
  XcStatus status = XcStatus::kOptimal;  ///< optimal | limit
  double upper_bound = 0;                ///< global upper bound over all types, points
  double solver_ms = 0;
  std::int64_t nodes = 0;  ///< branch-and-bound nodes expanded
  XcFlightStats stats;
  std::vector<XcDetectedFlight> flights;      ///< every flight detected in the file, in time order
  std::vector<XcDetectedFlight> not_flights;  ///< movement that is no flight (car rides,
                                              ///< ride-ups), each with its reason; flight: 0
  std::optional<int> utc_offset_min;          ///< local time = UTC + this, min (HFTZN; null: none)
  std::vector<XcDiagnostic> diagnostics;
  XcTrack track;
  std::optional<XcSearchTrace> search;  ///< present with --trace-search
  std::optional<XcClaim> claim;         ///< present with --claim

  std::optional<XcAirspaceCheck> airspace;  ///< present with --airspace
  std::optional<XcTerrainCheck> terrain;    ///< the ground under the track (with --terrain), or
                                            ///< what was skipped without one
};
OPTILINE_JSON_TYPE(XcScore, format, version, file, pilot, glider, date, site, g_record, rules, best,
                   solutions, status, upper_bound, solver_ms, nodes, stats, flights, not_flights,
                   utc_offset_min, diagnostics, track, search, claim, airspace, terrain)

}  // namespace optiline::model
