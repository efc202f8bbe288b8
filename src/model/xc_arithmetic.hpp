#pragma once
/** The arithmetic of an XC score in words (XC.md section 6): the one formula text every output
 *  writes (report, plates, KML/GPX, stdout) and the verification box, step by step in the order
 *  the rule set applies it. Read from the model only, so the renderer, the report and the CLI
 *  show the same figures. */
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

}  // namespace optiline::model
