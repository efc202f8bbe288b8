#pragma once
/** The arithmetic of an XC score in words (src/xc/README.md §Showing and verifying a score): the
 *  one formula text every output writes (report, plates, KML/GPX, stdout) and the verification box,
 *  step by step in the order the rule set applies it. Read from the model only, so the renderer,
 *  the report and the CLI show the same figures. */
#include <string>
#include <vector>

#include "model/xc_score.hpp"
#include "model/xc_traits.hpp"

namespace optiline::model {

/** The score formula with its deduction, e.g. "(121.73 km - 3.20 km) x 1.60 = 189.65";
 *  "123.85 km x 1.20 = 148.62" when nothing is deducted; "no valid solution" when not found. */
std::string score_formula(const XcSolution& solution);

/** One line of a verification box. */
struct XcVerifyStep {
  std::string step;    ///< what is computed: earth model, leg 1, sum, leg shares, closing, ...
  std::string detail;  ///< the figures, e.g. "40.123456 km measured, rounded to 0.01: 40.12 km"
};

/** The verification box of one solution: legs (earth model named) and their rounding, the sum,
 *  leg shares to three decimals where a threshold applies, the closing gap and how its limit is
 *  computed, the deduction, the multiplier and the final rounding. */
std::vector<XcVerifyStep> verification_steps(const XcRulesInfo& rules, const XcSolution& solution);

/** Leg `leg`'s share of the distance as every output shows it: rounded once, to 0.01 %, from the
 *  exact share of the scored legs, beside the rule's threshold where it has one, e.g.
 *  "28.65% >= 28%", "46.10% <= 45%" failing shows "46.10% > 45%"; "31.20%" without a rule. */
std::string leg_share_text(const XcSolution& solution, std::size_t leg);

/** Leg `leg`'s exact share of the scored legs' distance, % (0 when there is no such leg). */
double leg_share_percent(const XcSolution& solution, std::size_t leg);

/** One leg of a solution as flown: the times at its ends, its duration and speed. */
struct XcLegTiming {
  std::string from, to;          ///< point names: start, TP1, ..., finish (closing end)
  std::string from_utc, to_utc;  ///< ISO 8601 times of the fixes at its ends (empty: none)
  double km = 0;                 ///< the leg as scored, km
  double duration_s = -1;        ///< time between the ends' fixes, s (-1: not timed)
  double speed_kmh = 0;          ///< km / duration, km/h (0: not timed)
};

/** The legs of `solution` in flight order with their times. A closed type's last leg (back to
 *  TP1) is flown in two parts around the start/finish, so its time is last turnpoint to closing
 *  end plus closing start to TP1 (its `to_utc` is empty); an FAI out-and-return's midpoint
 *  turnpoint is not a fix, so its legs are not timed. The legs' times add up to the route's. */
std::vector<XcLegTiming> leg_timings(const XcSolution& solution);

/** The route's time, start (or closing start) to finish (or closing end), s (-1: not timed). */
double route_duration_s(const XcSolution& solution);

}  // namespace optiline::model
