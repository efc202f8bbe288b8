// The XC threshold rules on both sides of each boundary, on four-fix tracks built to order:
// the FAI 28% shortest leg, UK XC League flat triangles' 15% and 45% leg shares, XContest's
// 5% "closed" limit and FFVL's max(3 km, 5%) closing rule with its free 3 km. In every case
// the solver, proving every type, equals the independent re-scorer's exhaustive optimum
// (independent_scorer.hpp), and the type at the boundary is found on one side and not the other.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "independent_scorer.hpp"
#include "xc/solver.hpp"
#include "xc_indep_support.hpp"

namespace optiline::xc {
namespace {

/** The point `km` from `p` along `bearing_deg` on a sphere of 6371 km. */
geo::LatLon destination(geo::LatLon p, double bearing_deg, double km) {
  constexpr double kRad = 3.14159265358979323846 / 180;
  const double d = km / 6371.0, th = bearing_deg * kRad, la = p.lat_deg * kRad;
  const double lat2 =
      std::asin(std::sin(la) * std::cos(d) + std::cos(la) * std::sin(d) * std::cos(th));
  const double lon2 = p.lon_deg * kRad + std::atan2(std::sin(th) * std::sin(d) * std::cos(la),
                                                    std::cos(d) - std::sin(la) * std::sin(lat2));
  return {lat2 / kRad, lon2 / kRad};
}

/** Fixes A, B, C, E: an isosceles triangle with base AB of `base_km` and perimeter
 *  `perimeter_km` (apex C placed by bisection under the rule's earth model), then E `gap_km`
 *  from A towards B (the closing pair is A, E; triangles through E are smaller than ABC). */
std::vector<geo::LatLon> triangle_track(const indep::Rules& r, double base_km, double perimeter_km,
                                        double gap_km) {
  const geo::LatLon a{45.0, 6.0};
  const auto d = [&](geo::LatLon x, geo::LatLon y) {
    return indep::distance_km(r, {x.lat_deg, x.lon_deg}, {y.lat_deg, y.lon_deg});
  };
  // the base measured under the rule's earth model (the sphere's destination is only a guess)
  double lo = 0, hi = 2 * base_km;
  for (int i = 0; i < 100; ++i) {
    const double s = 0.5 * (lo + hi);
    (d(a, destination(a, 90, s)) < base_km ? lo : hi) = s;
  }
  const double along = 0.5 * (lo + hi);
  const geo::LatLon b = destination(a, 90, along), m = destination(a, 90, along / 2);
  lo = 0;
  hi = perimeter_km;
  for (int i = 0; i < 100; ++i) {
    const double h = 0.5 * (lo + hi);
    const geo::LatLon c = destination(m, 0, h);
    (d(a, b) + d(b, c) + d(c, a) < perimeter_km ? lo : hi) = h;
  }
  const geo::LatLon c = destination(m, 0, 0.5 * (lo + hi));
  lo = 0;
  hi = 2 * gap_km;
  for (int i = 0; i < 100; ++i) {
    const double s = 0.5 * (lo + hi);
    (d(a, destination(a, 90, s)) < gap_km ? lo : hi) = s;
  }
  return {a, b, c, destination(a, 90, 0.5 * (lo + hi))};
}

/** Solves `track` proving every type, checks it against the independent exhaustive optimum and
 *  returns whether type `code` was found. */
bool found(const std::string& rules_name, const std::vector<geo::LatLon>& track,
           const std::string& code) {
  const RuleSet rules = load_rules(rules_name);
  Solver solver(track, rules);
  SolverOptions o;
  o.prove_all_types = true;
  const SolverResult got = solver.solve(o);
  EXPECT_EQ(got.status, SolveStatus::kOptimal);
  test::expect_independent(rules, track, got, test::indep_optimum(rules, track));
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    if (rules.types[t].code == code) return got.types[t].found;
  }
  ADD_FAILURE() << "no type " << code;
  return false;
}

/** One track of a boundary table: the triangle (base, perimeter, closing gap, km) and whether
 *  type `code` is found on it. */
struct Side {
  double base_km, perimeter_km, gap_km;
  const char* code;
  bool found;
};

/** Solves every track of `sides` under `rules` and expects each type found or not as listed. */
void expect_sides(const char* rules, const std::vector<Side>& sides) {
  const indep::Rules r = indep::read_rules(rules);
  for (const Side& s : sides) {
    SCOPED_TRACE(testing::Message()
                 << std::setprecision(6) << rules << ": " << s.code << " on a " << s.base_km
                 << " km base, " << s.perimeter_km << " km perimeter, " << s.gap_km << " km gap");
    EXPECT_EQ(found(rules, triangle_track(r, s.base_km, s.perimeter_km, s.gap_km), s.code),
              s.found);
  }
}

TEST(XcRuleBoundary, FaiShortestLegAtLeast28Percent) {
  for (const char* rules : {"xcontest", "fai"}) {
    // legs 28.00 + 35.95 + 35.95: 28.03% of 99.90; 28.00 + 36.05 + 36.05: 27.97% of 100.10
    expect_sides(rules, {{28.0, 99.9, 0.1, "fai_triangle", true},
                         {28.0, 100.1, 0.1, "fai_triangle", false},
                         {28.0, 100.1, 0.1, "free_triangle", true}});
  }
}

TEST(XcRuleBoundary, UkFlatTriangleLegsBetween15And45Percent) {
  expect_sides(
      "xcleague",
      {// shortest leg 15.00 km of 99.80 (15.03%) is a flat triangle, of 100.20 (14.97%) not
       {15.0, 99.8, 0.1, "flat_triangle_35", true},
       {15.0, 100.2, 0.1, "flat_triangle_35", false},
       // longest leg 45.00 km of 100.20 (44.91%) is a flat triangle, of 99.80 (45.09%) not
       {45.0, 100.2, 0.1, "flat_triangle_35", true},
       {45.0, 99.8, 0.1, "flat_triangle_35", false}});
}

TEST(XcRuleBoundary, XContestClosedWithinFivePercent) {
  // perimeter 100.00 km: the closed limit is 5.00 km, the open one 20.00 km
  expect_sides("xcontest", {{33.3, 100.0, 4.98, "closed_fai_triangle", true},
                            {33.3, 100.0, 5.02, "closed_fai_triangle", false},
                            {33.3, 100.0, 5.02, "fai_triangle", true},
                            {33.3, 100.0, 19.9, "fai_triangle", true},
                            {33.3, 100.0, 20.1, "fai_triangle", false}});
}

TEST(XcRuleBoundary, FfvlClosesWithinThreeKmOrFivePercent) {
  expect_sides("ffvl", {// 40 km: max(3 km, 2 km) = 3 km, and a gap under 3 km is free
                        {13.3, 40.0, 2.98, "fai_triangle", true},
                        {13.3, 40.0, 3.02, "fai_triangle", false},
                        // 100 km: max(3 km, 5 km) = 5 km, the gap deducted
                        {33.3, 100.0, 4.98, "fai_triangle", true},
                        {33.3, 100.0, 5.02, "fai_triangle", false}});
}

}  // namespace
}  // namespace optiline::xc
