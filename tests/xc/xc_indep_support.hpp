#pragma once
// Applies the independent re-scorer (independent_scorer.hpp) to what the solver or the scorer
// reported: every found solution re-scores to exactly its score (two-sided: neither over- nor
// under-scored), and optionally every type's score equals the independent exhaustive optimum.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "independent_scorer.hpp"
#include "xc/solver.hpp"

namespace optiline::xc::test {

/** The independent points of a solver candidate on `track`. */
inline indep::Points indep_points(const std::vector<indep::Pos>& track, const CandidateScore& c) {
  const auto at = [&](std::int64_t i) { return track.at(static_cast<std::size_t>(i)); };
  indep::Points p;
  for (std::int64_t i : c.tp) p.tp.push_back(at(i));
  p.start = at(c.start);
  p.finish = at(c.finish);
  p.ix.push_back(c.start);
  for (std::int64_t i : c.tp) p.ix.push_back(i);
  p.ix.push_back(c.finish);
  return p;
}

/** Positions as the solver was given them (the scorer truncates before). */
inline std::vector<indep::Pos> indep_track(const std::vector<geo::LatLon>& track) {
  std::vector<indep::Pos> pos;
  for (const geo::LatLon& p : track) pos.push_back({p.lat_deg, p.lon_deg});
  return pos;
}

/** The independent exhaustive optimum of every type of `rules` (parallel to rules.types). */
inline std::vector<double> indep_optimum(const RuleSet& rules,
                                         const std::vector<geo::LatLon>& track) {
  std::vector<std::string> codes;
  for (const FlightType& t : rules.types) codes.push_back(t.code);
  return indep::exhaustive_best(indep::read_rules(rules.name), codes, indep_track(track));
}

/** The solver's result against the independent re-scorer and, when given, the independent
 *  exhaustive optimum `want` (from indep_optimum). */
inline void expect_independent(const RuleSet& rules, const std::vector<geo::LatLon>& track,
                               const SolverResult& got, const std::vector<double>& want = {}) {
  const indep::Rules ir = indep::read_rules(rules.name);
  const std::vector<indep::Pos> pos = indep_track(track);
  const bool exhaustive = !want.empty();
  ASSERT_EQ(got.types.size(), rules.types.size());
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    SCOPED_TRACE(rules.types[t].code);
    const TypeSolution& ts = got.types[t];
    if (exhaustive) {
      EXPECT_EQ(ts.found, want[t] > 0);
      EXPECT_NEAR(ts.found ? ts.best.score : 0.0, want[t], 1e-9);
      if (got.status != SolveStatus::kLimit) {
        EXPECT_GE(ts.upper_bound + 1e-9, want[t]);
      }
    }
    if (!ts.found) continue;
    const indep::Result r =
        indep::rescore(ir, ir.type(rules.types[t].code), indep_points(pos, ts.best));
    EXPECT_TRUE(r.valid) << r.why;
    EXPECT_NEAR(r.score, ts.best.score, 1e-9);
    EXPECT_NEAR(r.distance_km, ts.best.distance_km, 1e-9);
  }
}

}  // namespace optiline::xc::test
