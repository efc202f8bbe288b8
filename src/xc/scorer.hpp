#pragma once
/** The XC scorer facade: detects the flights of a parsed IGC file (flight_detect.hpp), scores
 *  one of them under one rule set and fills
 *  the whole model::XcScore (rules, best and per-type solutions, status and bounds, stats,
 *  diagnostics, the track for plates and, on request, the search trace). The CLI `optiline xc`,
 *  `optiline report` and the demo call only this. */
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <functional>
#include "model/xc_score.hpp"

#include "xc/candidate.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"

namespace optiline::xc {

/** Where score_flight's time went, ms (`optiline xc --timings`). */
struct ScoreTimings {
  double detect_ms = 0;   ///< flight detection
  double tree_ms = 0;     ///< the scored positions, their 3-D points and the box tree
  double bounds_ms = 0;   ///< per-fix furthest-distance bounds (open distance)
  double seed_ms = 0;     ///< first incumbents
  double search_ms = 0;   ///< branch and bound
  double results_ms = 0;  ///< solutions, statistics and track of the score
};

/** What to score and how long to search. */
struct ScoreOptions {
  std::optional<std::size_t> flight;   ///< 0-based index into the detected flights
                                       ///< (detect_flights); none: the default flight
  bool best_flight = false;            ///< score every detected flight and keep the best score
                                       ///< (ignores `flight`)
  double max_time_s = 0;               ///< stop the search after this long (0: no limit), s
  std::int64_t max_nodes = 0;          ///< stop after this many expanded nodes (0: no limit)
  std::size_t max_memory_mb = 1024;    ///< stop when the open-node queue would pass this, MiB
                                       ///< (a hostile track cannot exhaust memory); 0: no limit
  bool prove_all_types = false;        ///< prove each type's optimum (default: the best only;
                                       ///< the others are "dominated": they cannot beat it)
  bool trace_search = false;           ///< fill XcScore::search (tree levels, nodes, bounds)
  std::size_t trace_tree_levels = 9;   ///< levels of the rectangle tree in the trace (root=1 box)
  std::size_t trace_max_nodes = 2000;  ///< sampled B&B nodes kept in the trace
  ScoreTimings* timings = nullptr;     ///< where to record the time of each part (may be null)
  bool keep_track = true;              ///< fill XcScore::track (off where nothing reads it: a
                                       ///< lean score JSON without terrain, airspace or exports)
};

/** The positions the solver scores for flight `segment` of `igc` under `rules` (at the rule
 *  set's position resolution). */
std::vector<geo::LatLon> scored_track(const IgcFile& igc, const FlightSegment& segment,
                                      const RuleSet& rules);

/** The model point of fix `local` of a scored flight (position as scored, time, line). */
struct PointMaker {
  const IgcFile& igc;
  std::size_t first;                       ///< index into igc.fixes of the flight's first fix
  bool use_gnss;                           ///< GNSS altitude (else pressure altitude)
  const std::vector<geo::LatLon>& scored;  ///< the flight's positions as scored
  model::XcPoint operator()(std::int64_t local) const;
};

/** The model form of a scored candidate of type `ty`: legs (scored, measured and their shares),
 *  points (`point` maps a candidate fix index to its model point), perimeter, gap, deduction and
 *  scored distance. Status and bound are left for the caller. */
model::XcSolution make_solution(const RuleSet& rules, const FlightType& ty, const CandidateScore& c,
                                const std::function<model::XcPoint(std::int64_t)>& point);

/** What the score JSON records of a rule set: names, rounding and every type's rule. */
model::XcRulesInfo rules_info(const RuleSet& rules);

/** The track of flight `segment` of `igc` as a score carries it (XcScore::track). */
model::XcTrack flight_track(const IgcFile& igc, const FlightSegment& segment);

/** Puts back the track of a score written without it (`optiline xc` leaves it out unless
 *  --track) from `igc`, the file it was scored from: its scored flight's fix range, lines and
 *  take-off time must be the score's. Throws core::InputError when they are not. */
void reload_track(model::XcScore& score, const IgcFile& igc);

/** Scores the chosen flight of `igc` under `rules`. Throws OptionError(kFlight) when the flight
 *  index is out of range; a search that hits a limit is not an error (status "limit"). */
model::XcScore score_flight(const IgcFile& igc, const RuleSet& rules,
                            const ScoreOptions& options = {});

}  // namespace optiline::xc
