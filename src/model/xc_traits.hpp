#pragma once
/** The rule traits of each solution (kind, closed, leg-share limits and the solution's own
 *  shares), taken from the rule record the score carries (XcRulesInfo::types). Written in one
 *  place, used by the scorer and by every reader of a score file, so the JSON carries each rule
 *  once and the renderer asks the solution instead of re-deriving rules from a type code. */
#include "model/xc_score.hpp"

namespace optiline::model {

/** The rule of `solution`'s type as recorded in `rules` (nullptr for a score file written
 *  before rule details were recorded). */
const XcTypeRule* type_rule(const XcRulesInfo& rules, const XcSolution& solution);

/** A fraction as a percentage at 0.01 % (leg shares and the rule's share limits alike, so a
 *  0.28 limit reads 28, not 28.000000000000004). */
double percent_of(double fraction) noexcept;

/** Fills the traits of one solution from its type's rule in `rules`; without a recorded rule
 *  (files older than rules.types) the kind follows the solution's geometry (closing points and
 *  turnpoint count) and no share limit applies. */
void fill_traits(const XcRulesInfo& rules, XcSolution& solution);

/** The strictest shortest-leg share any triangle type of the score's rule set demands, % (the
 *  FAI condition, 28% in every built-in set; 0 when no triangle type sets one): the one place an
 *  FAI triangle is told from a flat one (UK XC League flat triangles demand 15% too). */
double fai_min_leg_percent(const XcScore& score);

/** Whether `solution` is an FAI triangle of `score`'s rule set: a triangle whose rule demands
 *  fai_min_leg_percent (a triangle with a looser share rule, or none, is flat). */
bool is_fai_triangle(const XcScore& score, const XcSolution& solution);

/** Fills the traits of every solution of `score` (best, solutions, the claim's solution). */
void fill_traits(XcScore& score);

}  // namespace optiline::model
