// The rule-carrying steps of claim verification (claim_steps.hpp), as described in
// src/xc/README.md §Showing and verifying a score.
#include "xc/claim_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/text.hpp"
#include "model/xc_arithmetic.hpp"
#include "xc/igc_parser.hpp"

namespace optiline::xc::claim_steps {
namespace {

using core::format_fixed;

/** "a better solution exists: ..." with the optimum's turnpoints, and the best of the claimed
 *  type where that beats the claim too. */
std::string better_solution_text(const model::XcScore& score, const std::string& type_name,
                                 const model::XcClaim& out) {
  std::string where;
  for (std::size_t i = 0; i < score.best.turnpoints.size(); ++i) {
    const auto& p = score.best.turnpoints[i];
    where += (i ? ", " : "") + std::string("TP") + std::to_string(i + 1) + " " +
             p.time_utc.substr(std::min<std::size_t>(11, p.time_utc.size()), 8) + " (" +
             format_fixed(p.lat, 5) + ", " + format_fixed(p.lon, 5) + ")";
  }
  std::string text = "a better solution exists: " + score.best.name + " " +
                     model::score_formula(score.best) + " points, " +
                     format_fixed(out.better_by, 2) + " more than the claim; " + where;
  if (out.same_type_score > out.computed_score + kScoreTolerance) {
    text += "; best " + type_name + ": " + format_fixed(out.same_type_score, 2) + " (" +
            model::json_name(out.same_type_status) + ")";
  }
  return text;
}

}  // namespace

std::vector<FixIndex> match_in_order(const std::vector<Candidates>& near) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<FixIndex> out(near.size(), FixIndex(-1));
  // cost[k][c]: the least sum over points up to k with point k at its candidate c; from[k][c]:
  // the candidate of the previous point with candidates (-1: none before).
  std::vector<std::vector<double>> cost(near.size());
  std::vector<std::vector<std::int64_t>> from(near.size());
  std::size_t prev = near.size();  // the last point with candidates so far
  for (std::size_t k = 0; k < near.size(); ++k) {
    if (near[k].empty()) continue;
    cost[k].assign(near[k].size(), kNone);
    from[k].assign(near[k].size(), -1);
    std::size_t j = 0;  // candidates of `prev` at or before the current one's index
    double best = prev == near.size() ? 0 : kNone;
    std::int64_t best_at = -1;
    for (std::size_t c = 0; c < near[k].size(); ++c) {
      if (prev < near.size()) {
        for (; j < near[prev].size() && near[prev][j].first <= near[k][c].first; ++j) {
          if (cost[prev][j] < best) best = cost[prev][j], best_at = static_cast<std::int64_t>(j);
        }
      }
      if (best < kNone) {
        cost[k][c] = best + near[k][c].second;
        from[k][c] = best_at;
      }
    }
    prev = k;
  }
  if (prev == near.size()) return out;
  const auto least = std::min_element(cost[prev].begin(), cost[prev].end());
  if (*least == kNone) {
    for (std::size_t k = 0; k < near.size(); ++k) {
      const auto it =
          std::min_element(near[k].begin(), near[k].end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      if (it != near[k].end()) out[k] = it->first;
    }
    return out;
  }
  std::int64_t c = least - cost[prev].begin();
  for (std::size_t k = prev + 1; k-- > 0;) {
    if (near[k].empty()) continue;
    out[k] = near[k][static_cast<std::size_t>(c)].first;
    c = from[k][static_cast<std::size_t>(c)];
    if (c < 0) break;
  }
  return out;
}

model::XcClaimCheck time_order_check(const std::vector<std::string>& roles,
                                     const std::vector<FixIndex>& matched,
                                     const std::vector<std::int64_t>& t_s, bool on_track) {
  bool ordered = true;
  std::string detail;
  for (std::size_t k = 0; k < matched.size() && ordered; ++k) {
    if (matched[k].value() < 0) continue;
    detail += (detail.empty() ? "" : " <= ") + roles[k] + " " + hms(t_s[k]);
    for (std::size_t j = 0; j < k && ordered; ++j) {
      if (matched[j].value() >= 0 && matched[j] > matched[k]) {
        ordered = false;
        detail =
            roles[k] + " (" + hms(t_s[k]) + ") comes before " + roles[j] + " (" + hms(t_s[j]) + ")";
      }
    }
  }
  if (!on_track && ordered) detail += " (points off the track not checked)";
  return {"time_order", ordered, detail};
}

std::vector<model::XcClaimCheck> rule_checks(const RuleSet& rules, const FlightType& ty,
                                             const CandidateScore& c) {
  std::vector<model::XcClaimCheck> out;
  if (ty.min_leg_fraction > 0 || ty.max_leg_fraction > 0) {
    std::string d = "shares of " + format_fixed(c.distance_km, 2) + " km:";
    bool ok = c.distance_km > 0;
    for (std::size_t i = 0; i < c.legs_km.size(); ++i) {
      d += (i ? ", " : " ") +
           format_fixed(c.distance_km > 0 ? 100 * c.legs_km[i] / c.distance_km : 0, 3) + "%";
      ok = ok && legs_within_fractions(ty, {c.legs_km[i]}, c.distance_km);
    }
    d += " (each";
    if (ty.min_leg_fraction > 0)
      d += " at least " + format_fixed(100 * ty.min_leg_fraction, 3) + "%";
    if (ty.max_leg_fraction > 0)
      d += " at most " + format_fixed(100 * ty.max_leg_fraction, 3) + "%";
    out.push_back({"legs", ok, d + ")"});
  }
  if (ty.min_distance_km > 0) {
    const bool ok = ty.scores_distance(c.distance_km);
    out.push_back({"min_distance", ok,
                   format_fixed(c.distance_km, 2) + " km" + (ok ? " >= " : " < ") +
                       format_fixed(ty.min_distance_km, 2) + " km"});
  }
  if (model::is_closed(ty.kind)) {
    const Closing closing = close_flight(rules, ty, c.distance_km, c.closing_km);
    out.push_back({"closing", closing.closed,
                   "gap " + format_fixed(c.closing_km, 3) + " km" +
                       (closing.closed ? " <= " : " > ") + "limit " +
                       format_fixed(closing.limit_km, 2) + " km"});
  }
  return out;
}

model::XcClaimCheck score_check(double claimed, const CandidateScore& c, bool all_matched,
                                const std::string& formula) {
  const bool ok = c.valid && std::abs(claimed - c.score) <= kScoreTolerance;
  return {"score", ok,
          "claimed " + format_fixed(claimed, 2) +
              (all_matched ? ", computed from the matched fixes "
                           : ", at the claimed positions (not all on the track, so not a score of "
                             "this flight) ") +
              (c.valid ? formula : std::string("0 (the type's rules fail)"))};
}

void compare_with_optimum(const model::XcScore& score, const std::string& type_name,
                          bool all_matched, model::XcClaim& out) {
  out.optimum_type = score.best.type;
  out.optimum_score = score.best.found ? score.best.score : 0;
  out.better_by = std::max(0.0, std::round((out.optimum_score - out.computed_score) * 100) / 100);
  for (const auto& s : score.solutions) {
    if (s.type == out.type) {
      out.same_type_score = s.found ? s.score : 0;
      out.same_type_status = s.status;
    }
  }
  const double above = out.computed_score - out.optimum_score;
  if (!all_matched) {
    out.better_by = 0;
    out.optimum_detail =
        "not compared with the optimum: the claim is not on the track (its "
        "score at the claimed positions is not a score of this flight); the "
        "flight's proven optimum is " +
        (score.best.found ? score.best.name + " " + model::score_formula(score.best) + " points"
                          : std::string("no valid solution"));
  } else if (above > kScoreTolerance && score.status == model::XcStatus::kOptimal) {
    out.optimum_detail = "the claim, on the track, scores " + format_fixed(above, 2) +
                         " points above the proven optimum " + format_fixed(out.optimum_score, 2) +
                         ": a bug in the optimiser, please report it with the IGC and claim files";
  } else if (out.better_by <= kScoreTolerance) {
    out.optimum_detail = "no better solution: the claim equals the optimum (" +
                         format_fixed(out.optimum_score, 2) + " points, " +
                         model::json_name(score.status) + ")";
  } else {
    out.optimum_detail = better_solution_text(score, type_name, out);
  }
}

}  // namespace optiline::xc::claim_steps
