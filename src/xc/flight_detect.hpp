#pragma once
/** Take-off and landing detection: splits a track into flights (hike-and-fly, top landings,
 *  car rides) from sustained ground speed and vertical speed, and picks the default flight.
 *
 *  Method (our own; thresholds chosen against the peer igc-xc-score's test flights): speeds are
 *  averaged over a centred 20 s window. A fix is "moving" when the window ground speed is over
 *  4 m/s or the window climb/sink rate is over 1.2 m/s in magnitude (no walker climbs 4300 m/h);
 *  it is "still" when the ground speed is under 2.5 m/s with under 0.35 m/s net and 0.6 m/s
 *  absolute vertical speed (standing, packing or hiking). A flight starts with 60 s of sustained
 *  moving fixes (take-off: the last still fix before them) and ends at the first 30 s of sustained
 *  still fixes (landing: the first of them). A gap in the fixes over 120 s while moving (signal
 *  loss in flight) does not end the flight when the first fix after it lies within an hour and
 *  40 m/s of the last: the flight goes on into the next flight if that one was already under way,
 *  else it ends at that first fix (the pilot landed during the gap, as igc-xc-score counts it;
 *  the peer's discontinuity.igc). Any other gap ends a flight. Every duration scales with the
 *  track's median fix interval I (src/xc/README.md §Flight detection): the half window is at least
 *  1.5 I, take-off 3 I, landing 6 I, a gap 5 I and the circling window 6 I, so a track thinned to
 *  every 10th or 20th fix gives the same flights as the original. Take-off's run lasts the time its
 *  fixes stand for (from midway to the fix before it to midway to the fix after it), a landing's
 *  run only the span of its fixes (sparse thermalling looks still for minutes). A segment with no
 *  circling (under 720 degrees of turn in one direction within 120 s) whose median ground speed is
 *  at least 10 m/s and which is level or climbing for at least half its time is taken as a car
 *  ride, not a flight. A segment that climbs at 2 m/s or more net from take-off to landing,
 *  climbing at least 80 % of its time and never circling, is a ride up (cable car, chairlift, car
 *  on a mountain road): a glider gains height only in lift and does so circling in thermals
 *  (src/xc/README.md §Ride-ups). */
#include <cstddef>
#include <vector>

#include "model/xc_score.hpp"
#include "xc/flight.hpp"

namespace optiline::xc {

/** What detect_flights found. */
struct FlightDetection {
  std::vector<FlightSegment> flights;            ///< flights in time order (at least one)
  std::vector<FlightSegment> not_flights;        ///< car rides and ride-ups, each with its reason
  std::size_t default_flight = 0;                ///< index into `flights`
  std::vector<model::XcDiagnostic> diagnostics;  ///< one info line per flight, car ride or choice
};

/** Detects flights in `fixes` (time ordered, at least one). `use_pressure_alt` picks the
 *  altitude used for vertical speed (GNSS when false). Never throws for a valid track: with no
 *  take-off found the whole track is one flight, as igc-xc-score does. */
FlightDetection detect_flights(const std::vector<Fix>& fixes, bool use_pressure_alt);

/** The flights of a parsed file (pressure altitude for vertical speeds where it has one): what
 *  the scorer calls before scoring one of them. */
FlightDetection detect_flights(const IgcFile& igc);

/** The flight scored by default: the one a pilot would submit, the longest in time among the
 *  genuine flights (ride-ups are not chosen while a genuine flight exists), ties to the larger
 *  extent (the greatest distance between two of its fixes) then the earlier. */
std::size_t choose_default_flight(const std::vector<Fix>& fixes,
                                  const std::vector<FlightSegment>& flights);

/** Greatest FAI-sphere distance between two fixes of [first, last], km (exact up to 1000 fixes,
 *  else on an even subsample of 1000, so within one sample spacing of the true extent). */
double segment_extent_km(const std::vector<Fix>& fixes, std::size_t first, std::size_t last);

}  // namespace optiline::xc
