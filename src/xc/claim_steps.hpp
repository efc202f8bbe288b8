#pragma once
/** The steps of check_claim (claim.hpp) that carry a rule of claim verification, each one
 *  function, declared here so each is unit-tested on its own (tests/xc/claim_test.cpp). */
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/strong_id.hpp"
#include "model/xc_score.hpp"
#include "xc/candidate.hpp"
#include "xc/rules.hpp"

namespace optiline::xc::claim_steps {

/** A fix of the scored flight (0: its take-off fix; -1: none), kept apart from the index of a
 *  claimed point, which the vectors below are indexed by. */
using FixIndex = core::StrongId<struct FixTag, std::int64_t>;

/** A claimed point's candidate fixes, each with its offset from the claimed position, m. */
using Candidates = std::vector<std::pair<FixIndex, double>>;

/** Claimed and computed scores agree to the 0.01 rounding, points. */
inline constexpr double kScoreTolerance = 0.005;

/** For each claimed point its candidate fixes (index, offset in m; a timed point has at most
 *  one): the choice, one fix per point with candidates, that keeps the points in time order
 *  (indices non-decreasing) with the least sum of offsets, ties to the earlier fixes; -1 for a
 *  point without candidates. Where no choice keeps the order, each point's nearest candidate
 *  (the time-order check then fails). A first-pass-after-the-previous-point rule would take a
 *  fly-by within the tolerance for the closing point the pilot landed on. */
std::vector<FixIndex> match_in_order(const std::vector<Candidates>& near);

/** The "time_order" check: the fixes `matched` (index per point in flight order, -1: off the
 *  track, skipped) never go back in time; `t_s` are their times (s), `roles` the points' names,
 *  and `on_track` false adds that off-track points were not checked. */
model::XcClaimCheck time_order_check(const std::vector<std::string>& roles,
                                     const std::vector<FixIndex>& matched,
                                     const std::vector<std::int64_t>& t_s, bool on_track);

/** The type's own rules on the claim's candidate `c`, each a check with its figures: "legs"
 *  (legs_within_fractions, when the type has leg shares), "min_distance" (when it has one) and
 *  "closing" (close_flight, closed kinds). */
std::vector<model::XcClaimCheck> rule_checks(const RuleSet& rules, const FlightType& ty,
                                             const CandidateScore& c);

/** The "score" check: the type's rules hold (`c.valid`) and `claimed` equals c.score within
 *  kScoreTolerance; `formula` is the claim solution's arithmetic (model::score_formula) and
 *  `all_matched` whether every point is a fix of the track. */
model::XcClaimCheck score_check(double claimed, const CandidateScore& c, bool all_matched,
                                const std::string& formula);

/** The claim against the flight's optimum in `score`: fills out's optimum_type, optimum_score,
 *  better_by, same_type_score, same_type_status and optimum_detail from out.computed_score
 *  (`type_name`: the claimed type's display name; an off-track claim is not compared). */
void compare_with_optimum(const model::XcScore& score, const std::string& type_name,
                          bool all_matched, model::XcClaim& out);

}  // namespace optiline::xc::claim_steps
