#pragma once
/** Exact scoring of one candidate (a choice of fixes) under one flight type: the score formula
 *  the solver proves optimal and the test oracle enumerates, in one place so both round alike.
 *  Formulas (after igc-xc-score's encoding of the rules, src/xc/README.md §Rule sets):
 *    leg_i = round_leg(d_i) - cylinder reductions; D = round_final(sum leg_i)
 *    open:     score = round_final(D * m)                       (D >= min distance)
 *    triangle: gap G = min d(s, e) over s <= t1, e >= t3; valid when G <= round_leg(max(fixed,
 *              relative * D)) and every leg within the leg fractions of D;
 *              score = round_final((D - penalty) * m), penalty = round_leg(G) when G > free
 *    out-and-return 2: D = round_final(2 round_leg(d(t1, t2))), closed like a triangle
 *    out-and-return 1: D = round_final(2 round_leg(d(t, mid(s, e)))), G = d(s, e). */
#include <cstdint>
#include <utility>
#include <vector>

#include "geo/earth.hpp"
#include "xc/rules.hpp"

namespace optiline::xc {

/** The closest start/finish pair of a closed flight: gap, s <= b and e >= a. */
struct ClosingPair {
  double gap_km = 0;
  std::int64_t start = -1, finish = -1;
};

/** What scoring a candidate needs to know about the track (the solver answers from its box
 *  tree, the test oracle by brute force). */
class TrackQueries {
 public:
  virtual ~TrackQueries() = default;
  /** Number of fixes. */
  virtual std::int64_t size() const = 0;
  /** Fix `i`, degrees. */
  virtual geo::LatLon latlon(std::int64_t i) const = 0;
  /** Exact distance under the rule set's earth model, km. */
  virtual double distance_km(geo::LatLon a, geo::LatLon b) = 0;
  /** Exact distance between fixes, km. */
  virtual double distance_km(std::int64_t i, std::int64_t j) = 0;
  /** max over s <= t of d(s, t) and its s. */
  virtual std::pair<double, std::int64_t> furthest_before(std::int64_t t) = 0;
  /** max over e >= t of d(t, e) and its e. */
  virtual std::pair<double, std::int64_t> furthest_after(std::int64_t t) = 0;
  /** min over s <= b, e >= a of d(s, e) (requires b <= a). */
  virtual ClosingPair closing(std::int64_t b, std::int64_t a) = 0;
};

/** The exact evaluation of a candidate under one type. */
struct CandidateScore {
  bool valid = false;
  double score = 0;        ///< points
  double distance_km = 0;  ///< scoring distance D, km
  double closing_km = 0;   ///< gap, km (closed kinds)
  double closing_limit_km = 0;
  double penalty_km = 0;                 ///< deducted gap, km
  std::vector<double> legs_km;           ///< as scored (rounded, cylinders deducted), km
  std::vector<std::int64_t> tp;          ///< turnpoint fixes (OAR1: the one turnpoint)
  std::int64_t start = -1, finish = -1;  ///< closing pair, or start/finish of open distance
  geo::LatLon mid;                       ///< OAR1: the second turnpoint (mid of start, finish)
};

/** Scores fixes t1 <= t2 <= t3 as an open distance (start/finish chosen furthest). */
CandidateScore score_open(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                          std::int64_t t1, std::int64_t t2, std::int64_t t3);
/** Scores turnpoints t1 <= t2 <= t3 as a triangle (closing pair chosen closest). */
CandidateScore score_triangle(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                              std::int64_t t1, std::int64_t t2, std::int64_t t3);
/** Scores turnpoints t1 <= t2 as an out-and-return around 2 turnpoints. */
CandidateScore score_out_and_return2(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                                     std::int64_t t1, std::int64_t t2);
/** Scores start s <= turnpoint t <= finish e as an FAI out-and-return around 1 turnpoint. */
CandidateScore score_out_and_return1(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                                     std::int64_t s, std::int64_t t, std::int64_t e);

/** The lat/lon midpoint the FAI out-and-return turns at (average of latitudes, longitudes). */
geo::LatLon out_and_return_mid(geo::LatLon s, geo::LatLon e) noexcept;

/** True when every leg lies within the type's leg fractions of `distance_km` (the FAI 28% rule,
 *  the UK flat 15-45% rule); the one place this comparison is written. */
bool legs_within_fractions(const FlightType& type, const std::vector<double>& legs_km,
                           double distance_km) noexcept;

/** The largest closing gap a closed type accepts at distance `distance_km`, km. */
double closing_limit_km(const RuleSet& rules, const FlightType& type, double distance_km) noexcept;

/** A closed flight under the closing rule. */
struct Closing {
  bool closed = false;    ///< the gap is within the limit
  double limit_km = 0;    ///< closing_limit_km at the distance, km
  double penalty_km = 0;  ///< deducted gap (leg rounding; 0 when free or not closed), km
  double score = 0;       ///< round_final((D - penalty) * m), points (0 when not closed; may
                          ///< be negative when the deduction exceeds D)
};

/** The closing rule (src/xc/README.md §Rule sets), the one place it is written: distance D closes
 *  with gap G when G <= closing_limit_km(D); a gap above the free distance is deducted at leg
 *  rounding. Used by the exact scorer, the search's node bounds and its seeds. */
Closing close_flight(const RuleSet& rules, const FlightType& type, double distance_km,
                     double gap_km) noexcept;

}  // namespace optiline::xc
