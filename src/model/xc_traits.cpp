// Rule traits of a solution from the score's rule record (xc_traits.hpp).
#include "model/xc_traits.hpp"

#include <algorithm>
#include <cmath>

namespace optiline::model {
namespace {

/** The kind of a solution read from a file without rule records: closed solutions with three
 *  turnpoints are triangles, with two the two-turnpoint out-and-return, with one the FAI
 *  out-and-return. */
XcFlightKind kind_from_geometry(const XcSolution& s) {
  if (s.closing.empty()) return XcFlightKind::kOpenDistance;
  if (s.turnpoints.size() >= 3) return XcFlightKind::kTriangle;
  return s.turnpoints.size() == 2 ? XcFlightKind::kOutAndReturn2 : XcFlightKind::kOutAndReturn1;
}

}  // namespace

const XcTypeRule* type_rule(const XcRulesInfo& rules, const XcSolution& s) {
  for (const XcTypeRule& r : rules.types) {
    if (r.type == s.type) return &r;
  }
  return nullptr;
}

double percent_of(double fraction) noexcept { return std::round(fraction * 1e4) / 100; }

void fill_traits(const XcRulesInfo& rules, XcSolution& s) {
  if (const XcTypeRule* rule = type_rule(rules, s)) {
    s.kind = rule->kind;
    s.min_leg_percent = percent_of(rule->min_leg_fraction);
    s.max_leg_percent = percent_of(rule->max_leg_fraction);
  } else {
    s.kind = kind_from_geometry(s);
    s.min_leg_percent = s.max_leg_percent = 0;
  }
  s.closed = is_closed(s.kind);
  s.shortest_leg_percent = s.longest_leg_percent = 0;
  if (!s.legs.empty()) {
    const auto [lo, hi] =
        std::minmax_element(s.legs.begin(), s.legs.end(),
                            [](const XcLeg& a, const XcLeg& b) { return a.percent < b.percent; });
    s.shortest_leg_percent = lo->percent;
    s.longest_leg_percent = hi->percent;
  }
}

double fai_min_leg_percent(const XcScore& score) {
  double strictest = 0;
  for (const XcSolution& s : score.solutions) {
    if (s.kind == XcFlightKind::kTriangle) strictest = std::max(strictest, s.min_leg_percent);
  }
  return strictest;
}

bool is_fai_triangle(const XcScore& score, const XcSolution& solution) {
  const double fai = fai_min_leg_percent(score);
  return solution.kind == XcFlightKind::kTriangle && fai > 0 && solution.min_leg_percent >= fai;
}

void fill_traits(XcScore& score) {
  fill_traits(score.rules, score.best);
  for (XcSolution& s : score.solutions) fill_traits(score.rules, s);
  if (score.claim) fill_traits(score.rules, score.claim->solution);
}

}  // namespace optiline::model
