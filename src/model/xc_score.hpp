#pragma once
/** The XC scorer's result (XC.md section 4): what the scorer writes and the renderer reads. */
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/json.hpp"

namespace optiline::model {

/** A fix used by a solution (turnpoint, closing point, start or finish). */
struct XcPoint {
  double lat = 0, lon = 0;    ///< degrees (WGS84)
  double alt_m = 0;           ///< GNSS altitude (pressure altitude if GNSS absent), m
  std::string time_utc;       ///< ISO 8601, e.g. 2022-07-16T12:34:56Z
  std::int64_t fix = 0;       ///< index into the usable fixes of the scored flight
  std::int64_t igc_line = 0;  ///< 1-based line number in the IGC file
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcPoint, lat, lon, alt_m, time_utc, fix, igc_line)

/** One leg of a solution. */
struct XcLeg {
  double km = 0;       ///< leg length as scored (rounded per the rule set), km
  double percent = 0;  ///< share of the perimeter (triangles) or of the distance, %
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcLeg, km, percent)

/** The best solution of one flight type under one rule set. */
struct XcSolution {
  std::string type;    ///< code from the rule file, e.g. free_flight, flat_triangle, fai_triangle
  std::string name;    ///< display name from the rule file, e.g. "FAI Triangle"
  bool found = false;  ///< false when no valid solution of this type exists
  double score = 0;    ///< points
  double distance_km = 0;  ///< scoring distance (after the gap deduction), km
  double multiplier = 1;
  double closing_km = 0;        ///< closing gap, km (0 for open types)
  double closing_limit_km = 0;  ///< largest gap the rule allows for this solution, km
  std::vector<XcLeg> legs;
  std::vector<XcPoint> turnpoints;
  std::vector<XcPoint> closing;    ///< the two closing points (triangles, out-and-return)
  std::vector<XcPoint> endpoints;  ///< start and finish (open distance types)
  std::string status;              ///< optimal | limit | none | dominated (cannot beat best)
  double upper_bound = 0;          ///< proven upper bound on this type's score
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcSolution, type, name, found, score, distance_km,
                                                multiplier, closing_km, closing_limit_km, legs,
                                                turnpoints, closing, endpoints, status, upper_bound)

/** The rule set that scored the flight. */
struct XcRulesInfo {
  std::string name, version, earth_model, source, source_date;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcRulesInfo, name, version, earth_model, source,
                                                source_date)

/** Flight statistics of the scored flight segment. */
struct XcFlightStats {
  XcPoint takeoff, landing;
  double duration_s = 0;
  double max_alt_m = 0;
  double min_alt_m = 0;
  double track_length_km = 0;
  std::int64_t fixes = 0;  ///< usable fixes in the scored flight
  int flight = 1;          ///< 1-based index of the scored flight among those detected
  int flights = 1;         ///< flights detected in the file
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcFlightStats, takeoff, landing, duration_s,
                                                max_alt_m, min_alt_m, track_length_km, fixes,
                                                flight, flights)

/** A parser or scorer diagnostic (line 0: not tied to a line). */
struct XcDiagnostic {
  std::int64_t line = 0;
  std::string severity;  ///< info | warning
  std::string message;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcDiagnostic, line, severity, message)

/** The scored flight's track, column-wise (for plates). */
struct XcTrack {
  std::vector<double> lat, lon;   ///< degrees
  std::vector<double> alt_m;      ///< m
  std::vector<std::int64_t> t_s;  ///< seconds since 00:00 UTC of the flight date (may pass 86400)
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcTrack, lat, lon, alt_m, t_s)

/** A lat/lon rectangle (one node of the bounding-rectangle tree or one box of a B&B node). */
struct XcBox {
  double lat_min = 0, lat_max = 0, lon_min = 0, lon_max = 0;  ///< degrees
  std::int64_t first = 0, last = 0;  ///< fix index range it bounds (inclusive)
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcBox, lat_min, lat_max, lon_min, lon_max, first,
                                                last)

/** One branch-and-bound node: the boxes of its turnpoint ranges, its bound and its fate. */
struct XcSearchNode {
  std::string type;          ///< flight type it was bounding
  std::vector<XcBox> boxes;  ///< one per turnpoint range
  double bound = 0;          ///< upper bound on the score inside this node
  std::string outcome;       ///< expanded | pruned | solution
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcSearchNode, type, boxes, bound, outcome)

/** Bound vs incumbent over the search (one sample per so many nodes). */
struct XcBoundSample {
  std::int64_t node = 0;
  double upper_bound = 0, incumbent = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcBoundSample, node, upper_bound, incumbent)

/** The record of the search for the renderer (a bounded sample, not every node). */
struct XcSearchTrace {
  std::vector<std::vector<XcBox>> tree_levels;  ///< bounding-rectangle tree, root level first
  std::vector<XcSearchNode> nodes;              ///< expanded and pruned B&B nodes (sampled)
  std::vector<XcBoundSample> bound_history;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcSearchTrace, tree_levels, nodes, bound_history)

/** The whole score, format "optiline-xc-score/1". */
struct XcScore {
  std::string format = "optiline-xc-score/1";
  std::string version;              ///< optiline version that wrote it
  std::string file;                 ///< IGC file scored
  std::string pilot, glider, date;  ///< from the IGC header (date ISO yyyy-mm-dd)
  std::string g_record;             ///< absent | present, not verified
  XcRulesInfo rules;
  XcSolution best;
  std::vector<XcSolution> solutions;  ///< one per flight type of the rule set
  std::string status;                 ///< optimal | limit
  double upper_bound = 0;             ///< global upper bound over all types, points
  double solver_ms = 0;
  std::int64_t nodes = 0;  ///< branch-and-bound nodes expanded
  XcFlightStats stats;
  std::vector<XcDiagnostic> diagnostics;
  XcTrack track;
  std::optional<XcSearchTrace> search;  ///< present with --trace-search
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(XcScore, format, version, file, pilot, glider, date,
                                                g_record, rules, best, solutions, status,
                                                upper_bound, solver_ms, nodes, stats, diagnostics,
                                                track, search)

}  // namespace optiline::model
