// Claim verification (src/xc/claim.hpp): a claim made from optiline's own best solution verifies;
// a turnpoint moved 5 km off the track, points out of time order, a wrong claimed score and an
// FAI triangle whose shortest leg misses 28% by a hair do not; bad claim files are input errors.
// Figures are checked against an independent haversine re-computation in this file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "xc/claim.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

using nlohmann::json;

struct LatLonDeg {
  double lat, lon;
};

/** Independent FAI-sphere distance, km. */
double haversine_km(LatLonDeg a, LatLonDeg b) {
  constexpr double r = std::numbers::pi / 180;
  const double dlat = (b.lat - a.lat) * r, dlon = (b.lon - a.lon) * r;
  const double h = std::pow(std::sin(dlat / 2), 2) +
                   std::cos(a.lat * r) * std::cos(b.lat * r) * std::pow(std::sin(dlon / 2), 2);
  return 2 * 6371.0 * std::asin(std::sqrt(h));
}

double round2(double v) { return std::round(v * 100) / 100; }

/** An IGC flight along `corners` (flown in order at ~12 m/s, a fix every 2 s), climbing and
 *  sinking gently so it reads as flying. Returns the text; fixes land on the corners exactly. */
std::string flight_igc(const std::vector<LatLonDeg>& corners) {
  std::string o = "AXXX001\r\nHFDTEDATE:030619,01\r\nHFPLTPILOTINCHARGE:Claim Test\r\n";
  int t = 10 * 3600;
  int i = 0;
  auto b_record = [&](LatLonDeg p) {
    const auto lat_mmm = static_cast<long>(std::lround(std::abs(p.lat) * 60000));
    const auto lon_mmm = static_cast<long>(std::lround(std::abs(p.lon) * 60000));
    char b[96];
    std::snprintf(b, sizeof b, "B%02d%02d%02d%02ld%05ld%c%03ld%05ld%cA%05d%05d\r\n", t / 3600,
                  t / 60 % 60, t % 60, lat_mmm / 60000, lat_mmm % 60000, p.lat >= 0 ? 'N' : 'S',
                  lon_mmm / 60000, lon_mmm % 60000, p.lon >= 0 ? 'E' : 'W',
                  1500 + static_cast<int>(300 * std::sin(i * 0.01)),
                  1520 + static_cast<int>(300 * std::sin(i * 0.01)));
    o += b;
    t += 2;
    ++i;
  };
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const double km = haversine_km(corners[k], corners[k + 1]);
    const int steps = std::max(1, static_cast<int>(km * 1000 / 24));
    for (int s = 0; s < steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      b_record({corners[k].lat + (corners[k + 1].lat - corners[k].lat) * f,
                corners[k].lon + (corners[k + 1].lon - corners[k].lon) * f});
    }
  }
  b_record(corners.back());
  return o;
}

/** A point `km_east`, `km_north` from (46, 7) on the sphere (small offsets). */
LatLonDeg at(double km_east, double km_north) {
  return {46.0 + km_north / 111.19492664,
          7.0 + km_east / (111.19492664 * std::cos(46.0 * std::numbers::pi / 180))};
}

json point_json(const model::XcPoint& p, bool timed) {
  json j = {{"lat", p.lat}, {"lon", p.lon}};
  if (timed) j["time_utc"] = p.time_utc;
  return j;
}

/** A claim JSON made from a solution of the score JSON. */
json claim_from(const model::XcSolution& s, bool timed = true) {
  json j = {{"type", s.type}, {"score", s.score}};
  for (const char* key : {"turnpoints", "closing", "endpoints"}) {
    const auto& v = std::string(key) == "turnpoints" ? s.turnpoints
                    : std::string(key) == "closing"  ? s.closing
                                                     : s.endpoints;
    if (v.empty()) continue;
    j[key] = json::array();
    for (const auto& p : v) j[key].push_back(point_json(p, timed));
  }
  return j;
}

const model::XcClaimCheck& check(const model::XcClaim& c, const std::string& name) {
  for (const auto& k : c.checks) {
    if (k.check == name) return k;
  }
  throw std::runtime_error("no check " + name);
}

class ClaimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A triangle of 20, 20 and ~17 km with a 1.5 km closing gap: every type but FAI-closed fits.
    corners_ = {at(0, 0), at(0.8, 0.3), at(20, 0), at(10, 16.5), at(1.2, 1.2)};
    igc_ = parse_igc(flight_igc(corners_), "claim-test.igc");
    rules_ = load_rules("xcontest");
    ScoreOptions o;
    o.prove_all_types = true;
    score_ = score_flight(igc_, rules_, o);
  }
  model::XcClaim verify(const json& claim) {
    return check_claim(igc_, rules_, parse_claim(claim.dump(), "claim.json"), score_);
  }
  std::vector<LatLonDeg> corners_;
  IgcFile igc_;
  RuleSet rules_;
  model::XcScore score_;
};

TEST_F(ClaimTest, EveryBestSolutionVerifiesAsItsOwnClaim) {
  int checked = 0;
  for (const auto& s : score_.solutions) {
    if (!s.found) continue;
    for (bool timed : {true, false}) {
      const model::XcClaim c = verify(claim_from(s, timed));
      EXPECT_TRUE(c.valid) << s.type << (timed ? " by time" : " by position");
      EXPECT_NEAR(c.computed_score, s.score, 1e-9) << s.type;
      EXPECT_NEAR(c.solution.perimeter_km, s.perimeter_km, 1e-9) << s.type;
      EXPECT_NEAR(c.solution.deducted_km, s.deducted_km, 1e-9) << s.type;
      for (const auto& p : c.points) EXPECT_LT(p.offset_m, 0.5) << s.type << " " << p.role;
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);
  // The best claim is the optimum; a lesser type's claim is told how much better the best is.
  const model::XcClaim best = verify(claim_from(score_.best));
  EXPECT_DOUBLE_EQ(best.better_by, 0);
  const model::XcSolution& free = score_.solutions.front();
  ASSERT_EQ(free.type, "free_flight");
  const model::XcClaim lesser = verify(claim_from(free));
  EXPECT_NEAR(lesser.better_by, round2(score_.best.score - free.score), 1e-9);
  EXPECT_NE(lesser.optimum_detail.find("a better solution exists"), std::string::npos);
}

TEST_F(ClaimTest, ScoreMatchesAnIndependentRecomputation) {
  // Closed free triangle on the three far corners, closing from the first to the last fix.
  json claim = {{"type", "free_triangle"},
                {"turnpoints",
                 {{{"lat", corners_[1].lat}, {"lon", corners_[1].lon}},
                  {{"lat", corners_[2].lat}, {"lon", corners_[2].lon}},
                  {{"lat", corners_[3].lat}, {"lon", corners_[3].lon}}}},
                {"closing",
                 {{{"lat", corners_[0].lat}, {"lon", corners_[0].lon}},
                  {{"lat", corners_[4].lat}, {"lon", corners_[4].lon}}}},
                {"score", 0}};
  // The fixes are at the IGC's 0.001' resolution: use the parsed fixes as the oracle's input.
  const auto& f = igc_.fixes;
  auto nearest = [&](LatLonDeg p) {
    LatLonDeg best{f[0].lat_deg, f[0].lon_deg};
    for (const auto& x : f) {
      if (haversine_km(p, {x.lat_deg, x.lon_deg}) < haversine_km(p, best))
        best = {x.lat_deg, x.lon_deg};
    }
    return best;
  };
  const LatLonDeg s = nearest(corners_[0]), a = nearest(corners_[1]), b = nearest(corners_[2]),
                  c = nearest(corners_[3]), e = nearest(corners_[4]);
  const double p =
      round2(round2(haversine_km(a, b)) + round2(haversine_km(b, c)) + round2(haversine_km(c, a)));
  const double gap = round2(haversine_km(s, e));
  const double expected = round2((p - gap) * 1.2);
  claim["score"] = expected;
  const model::XcClaim r = verify(claim);
  EXPECT_TRUE(r.valid) << r.checks.back().detail;
  EXPECT_NEAR(r.computed_score, expected, 1e-9);
  EXPECT_NEAR(r.solution.perimeter_km, p, 1e-9);
  EXPECT_NEAR(r.solution.deducted_km, gap, 1e-9);
  EXPECT_GT(gap, 1.0);  // the deduction is really exercised
}

TEST_F(ClaimTest, TurnpointMovedFiveKmOffTheTrackFails) {
  json claim = claim_from(score_.best, false);
  const double lat = claim["turnpoints"][1]["lat"].get<double>();
  claim["turnpoints"][1]["lat"] = lat + 5.0 / 111.19492664;  // 5 km north of the track
  const model::XcClaim c = verify(claim);
  EXPECT_FALSE(c.valid);
  EXPECT_FALSE(check(c, "on_track").ok);
  EXPECT_NE(check(c, "on_track").detail.find("TP2"), std::string::npos);
  EXPECT_FALSE(c.points[2].matched);
  EXPECT_GT(c.points[2].offset_m, 2000);  // the nearest fix is kilometres away
  // The same claim by time: the fix at that time is 5 km from the claimed position.
  json timed = claim_from(score_.best, true);
  timed["turnpoints"][1]["lat"] = lat + 5.0 / 111.19492664;
  const model::XcClaim t = verify(timed);
  EXPECT_FALSE(t.valid);
  EXPECT_NEAR(t.points[2].offset_m, 5000, 60);
}

// Claim turnpoints moved 2 km outward, off the track: scored at the claimed positions the
// triangle is larger than the proven optimum (a public claim printed "computed 418.67" against an
// optimum of 407.60, then "the claim equals the optimum"). That score is named apart and never
// compared with the optimum; the computed score, from matched fixes, is 0.
TEST_F(ClaimTest, OffTrackClaimNeverOutscoresTheOptimum) {
  json claim = claim_from(score_.best, false);
  ASSERT_EQ(claim["turnpoints"].size(), 3u);
  double clat = 0, clon = 0;
  for (const auto& p : claim["turnpoints"]) {
    clat += p["lat"].get<double>() / 3;
    clon += p["lon"].get<double>() / 3;
  }
  for (auto& p : claim["turnpoints"]) {
    const LatLonDeg tp{p["lat"].get<double>(), p["lon"].get<double>()};
    const double d = haversine_km(tp, {clat, clon});
    p["lat"] = clat + (tp.lat - clat) * (d + 2) / d;
    p["lon"] = clon + (tp.lon - clon) * (d + 2) / d;
  }
  const model::XcClaim c = verify(claim);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.scored_from, "claimed positions");
  EXPECT_DOUBLE_EQ(c.computed_score, 0);
  EXPECT_GT(c.position_score, c.optimum_score + 1);  // the case: above the optimum
  EXPECT_EQ(c.better_by, 0);
  EXPECT_EQ(c.optimum_detail.find("equals the optimum"), std::string::npos) << c.optimum_detail;
  EXPECT_NE(c.optimum_detail.find("not compared with the optimum"), std::string::npos);
  EXPECT_NE(check(c, "score").detail.find("at the claimed positions"), std::string::npos);
  // The claim on the track: computed from the matched fixes, at most the optimum.
  const model::XcClaim on = verify(claim_from(score_.best, false));
  EXPECT_EQ(on.scored_from, "matched fixes");
  EXPECT_LE(on.computed_score, on.optimum_score + 0.005);
  EXPECT_DOUBLE_EQ(on.position_score, 0);
  EXPECT_NE(check(on, "score").detail.find("computed from the matched fixes"), std::string::npos);
}

/** `from` moved `m` metres north (dm > 0) or south on the FAI sphere, as the independent
 *  haversine measures it (a meridian arc: its length is R times the latitude step). */
LatLonDeg moved_north(LatLonDeg from, double m) {
  return {from.lat + m / 1000 / 6371.0 * 180 / std::numbers::pi, from.lon};
}

// The on-track tolerance holds on both sides: a claimed point 1 m inside it is on the track and
// 1 m outside it is not, for a turnpoint and for each closing point, matched by time (offset from
// the fix of that second) and by position (offset from the nearest fix), at the default
// tolerance (no "tolerance_m": 50 m, written here independently of kDefaultClaimToleranceM) and
// at tolerances the claim sets. Offsets are measured here, by haversine to the parsed fixes.
TEST_F(ClaimTest, ToleranceHoldsOnBothSidesOfTheLimit) {
  const model::XcSolution& best = score_.best;
  ASSERT_EQ(best.turnpoints.size(), 3u);
  ASSERT_EQ(best.closing.size(), 2u);
  const auto& f = igc_.fixes;
  auto nearest_fix_m = [&](LatLonDeg p) {
    double d = 1e18;
    for (const auto& x : f) d = std::min(d, 1000 * haversine_km(p, {x.lat_deg, x.lon_deg}));
    return d;
  };
  // The point of `from` whose nearest-fix distance is `target_m`, along the meridian direction
  // (north or south) that leaves the track fastest: bisection on the step.
  auto off_the_track = [&](LatLonDeg from, double target_m) {
    const double dir =
        nearest_fix_m(moved_north(from, 200)) >= nearest_fix_m(moved_north(from, -200)) ? 1.0
                                                                                        : -1.0;
    double lo = 0, hi = 2000;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (nearest_fix_m(moved_north(from, dir * mid)) < target_m ? lo : hi) = mid;
    }
    return moved_north(from, dir * 0.5 * (lo + hi));
  };
  struct Moved {
    const char* key;
    std::size_t index;
    const char* role;
  };
  int cases = 0;
  for (const std::optional<double> set :
       {std::optional<double>(), std::optional<double>(20.0), std::optional<double>(120.0)}) {
    const double tolerance_m = set.value_or(50.0);
    for (const Moved m : {Moved{"turnpoints", 1, "TP2"}, Moved{"closing", 0, "closing start"},
                          Moved{"closing", 1, "closing end"}}) {
      for (const bool timed : {true, false}) {
        for (const double side : {-1.0, 1.0}) {
          const double want_m = tolerance_m + side;  // 1 m inside, 1 m outside
          json claim = claim_from(best, timed);
          if (set) claim["tolerance_m"] = *set;
          json& p = claim[m.key][m.index];
          const LatLonDeg fix{p["lat"].get<double>(), p["lon"].get<double>()};
          const LatLonDeg to = timed ? moved_north(fix, want_m) : off_the_track(fix, want_m);
          p["lat"] = to.lat;
          p["lon"] = to.lon;
          const std::string what = std::string(m.role) + (timed ? " by time" : " by position") +
                                   " at " + std::to_string(want_m) + " m, tolerance " +
                                   std::to_string(tolerance_m) + (set ? " (set)" : " (default)");
          // The offset as measured here: from the fix of that second, or the nearest fix.
          const double offset_m = timed ? 1000 * haversine_km(fix, to) : nearest_fix_m(to);
          ASSERT_NEAR(offset_m, want_m, 0.05) << what;
          const model::XcClaim c = verify(claim);
          EXPECT_DOUBLE_EQ(c.tolerance_m, tolerance_m) << what;
          EXPECT_EQ(check(c, "on_track").ok, side < 0)
              << what << ": " << check(c, "on_track").detail;
          const auto point = std::find_if(c.points.begin(), c.points.end(),
                                          [&](const auto& q) { return q.role == m.role; });
          ASSERT_NE(point, c.points.end()) << what;
          EXPECT_EQ(point->matched, side < 0) << what;
          if (side < 0) {
            EXPECT_NEAR(point->offset_m, want_m, 0.1) << what;
          } else {
            EXPECT_FALSE(c.valid) << what;
            EXPECT_NE(check(c, "on_track").detail.find(m.role), std::string::npos) << what;
          }
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 36);
}

TEST_F(ClaimTest, PointsOutOfTimeOrderFail) {
  json claim = claim_from(score_.best, true);
  std::swap(claim["turnpoints"][0], claim["turnpoints"][1]);
  const model::XcClaim c = verify(claim);
  EXPECT_TRUE(check(c, "on_track").ok);
  EXPECT_FALSE(check(c, "time_order").ok);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(check(c, "time_order").detail.find("comes before"), std::string::npos);
}

TEST_F(ClaimTest, WrongClaimedScoreFailsOnlyTheScoreCheck) {
  for (double delta : {0.01, -0.01}) {
    json claim = claim_from(score_.best, true);
    claim["score"] = score_.best.score + delta;
    const model::XcClaim c = verify(claim);
    EXPECT_FALSE(c.valid);
    for (const auto& k : c.checks) EXPECT_EQ(k.ok, k.check != "score") << k.check;
    EXPECT_NEAR(c.computed_score, score_.best.score, 1e-9);
  }
}

// Points without times are matched together, in time order, nearest: after TP3 the track flies
// past the landing point 44 m off before it comes back and lands on it. The closing end claimed
// at the landing is the landing fix, not the fly-by (the first pass after TP3, which makes the gap
// 67 m, not 50 m, and the score 0.02 lower); a closing start claimed at the landing point (with
// 60 m tolerance) is the take-off fix 50 m away, the one pass before TP1, not the landing fix
// (the nearest fix, after TP3: out of time order).
TEST(ClaimPositions, MatchesKeepTimeOrderAndTakeTheNearestPass) {
  const LatLonDeg takeoff = at(1.2, 1.25), tp1 = at(20, 0), tp2 = at(10, 16.5), tp3 = at(0.5, 4),
                  beyond = at(1.4357, 0), landing = at(1.2, 1.2);
  const IgcFile igc =
      parse_igc(flight_igc({takeoff, tp1, tp2, tp3, beyond, landing}), "fly-by.igc");
  const RuleSet rules = load_rules("xcontest");
  const model::XcScore score = score_flight(igc, rules);
  ASSERT_EQ(score.stats.fixes, static_cast<std::int64_t>(igc.fixes.size()));  // one flight
  const auto& f = igc.fixes;
  const LatLonDeg first{f.front().lat_deg, f.front().lon_deg},
      last{f.back().lat_deg, f.back().lon_deg};
  auto nearest = [&](LatLonDeg p) {
    LatLonDeg best = first;
    for (const auto& x : f) {
      if (haversine_km(p, {x.lat_deg, x.lon_deg}) < haversine_km(p, best))
        best = {x.lat_deg, x.lon_deg};
    }
    return best;
  };
  const LatLonDeg a = nearest(tp1), b = nearest(tp2), c = nearest(tp3);
  const double p =
      round2(round2(haversine_km(a, b)) + round2(haversine_km(b, c)) + round2(haversine_km(c, a)));
  const double gap = round2(haversine_km(first, last));
  ASSERT_NEAR(gap, 0.05, 1e-9);
  // The fly-by: the fix of the pass after TP3 nearest to the landing, off by 44-46 m.
  double fly_by_m = 1e9;
  std::size_t fly_by = 0;
  for (std::size_t i = 0; i + 30 < f.size(); ++i) {
    const double d = 1000 * haversine_km(landing, {f[i].lat_deg, f[i].lon_deg});
    if (i > f.size() / 2 && d < fly_by_m) fly_by_m = d, fly_by = i;
  }
  ASSERT_GT(fly_by_m, 40);
  ASSERT_LT(fly_by_m, 47);
  ASSERT_GT(round2(haversine_km(first, {f[fly_by].lat_deg, f[fly_by].lon_deg})), gap + 0.015);
  const double expected = round2((p - gap) * 1.2);
  auto claim = [&](LatLonDeg start, double tolerance_m) {
    json j = {{"type", "free_triangle"}, {"score", expected}, {"tolerance_m", tolerance_m}};
    for (LatLonDeg t : {tp1, tp2, tp3}) j["turnpoints"].push_back({{"lat", t.lat}, {"lon", t.lon}});
    for (LatLonDeg e : {start, landing}) j["closing"].push_back({{"lat", e.lat}, {"lon", e.lon}});
    return check_claim(igc, rules, parse_claim(j.dump(), "fly-by.json"), score);
  };
  const model::XcClaim landed = claim(takeoff, 50);
  EXPECT_TRUE(landed.valid) << check(landed, "score").detail;
  ASSERT_EQ(landed.points.size(), 5u);
  EXPECT_EQ(landed.points[4].fix.igc_line, f.back().igc_line);
  EXPECT_LT(landed.points[4].offset_m, 2);
  EXPECT_NEAR(landed.computed_score, expected, 1e-9);
  EXPECT_NEAR(landed.solution.deducted_km, gap, 1e-9);

  const model::XcClaim started = claim(landing, 60);
  EXPECT_TRUE(check(started, "time_order").ok) << check(started, "time_order").detail;
  EXPECT_TRUE(started.valid) << check(started, "score").detail;
  EXPECT_EQ(started.points[0].fix.igc_line, f.front().igc_line);
  EXPECT_NEAR(started.points[0].offset_m, 50, 2);
  EXPECT_EQ(started.points[4].fix.igc_line, f.back().igc_line);
}

TEST(ClaimFai, ShortestLegMissingTwentyEightPercentByAHairFails) {
  // Legs of 20 and 20 km and a third leg of 15.53 km: share 27.97%, under 28% by 0.03 points.
  const double c_km = 15.53;
  const double half = c_km / 2;
  const double h = std::sqrt(20.0 * 20.0 - half * half);
  const std::vector<LatLonDeg> tri = {at(0, 0), at(0, 0.2), at(half, h + 0.2), at(c_km, 0.2),
                                      at(0.1, 0)};
  const IgcFile igc = parse_igc(flight_igc(tri), "fai-hair.igc");
  const RuleSet rules = load_rules("xcontest");
  const model::XcScore score = score_flight(igc, rules);
  auto claim = [&](const std::string& type, double points) {
    json j = {{"type", type},
              {"score", points},
              {"turnpoints", json::array()},
              {"closing", json::array()}};
    for (int k : {1, 2, 3}) j["turnpoints"].push_back({{"lat", tri[k].lat}, {"lon", tri[k].lon}});
    for (int k : {0, 4}) j["closing"].push_back({{"lat", tri[k].lat}, {"lon", tri[k].lon}});
    return check_claim(igc, rules, parse_claim(j.dump(), "hair.json"), score);
  };
  const model::XcClaim fai = claim("fai_triangle", 0);
  EXPECT_FALSE(fai.valid);
  const auto& legs = check(fai, "legs");
  EXPECT_FALSE(legs.ok);
  // The shares to three decimals, recomputed here from the scored legs.
  const auto& l = fai.solution.legs;
  ASSERT_EQ(l.size(), 3u);
  const double p = l[0].km + l[1].km + l[2].km;
  const double shortest = std::min({l[0].km, l[1].km, l[2].km}) / p * 100;
  EXPECT_GT(shortest, 27.9);
  EXPECT_LT(shortest, 28.0);
  char share[32];
  std::snprintf(share, sizeof share, "%.3f%%", shortest);
  EXPECT_NE(legs.detail.find(share), std::string::npos) << legs.detail;
  EXPECT_DOUBLE_EQ(fai.computed_score, 0);
  // The same points as a flat triangle hold.
  const model::XcClaim flat = claim("free_triangle", 0);
  EXPECT_TRUE(check(flat, "closing").ok);
  EXPECT_GT(flat.computed_score, 0);
}

TEST(ClaimFile, BadFilesAreInputErrorsNamingTheField) {
  const RuleSet rules = load_rules("xcontest");
  struct Case {
    std::string text, where;
  };
  const std::vector<Case> cases = {
      {"not json", "c.json"},
      {"[1]", "c.json#/"},
      {R"({"score": 1})", "c.json#/type"},
      {R"({"type": "fai_triangle"})", "c.json#/score"},
      {R"({"type": "fai_triangle", "score": 1, "turnpoints": [{"lat": 95, "lon": 7}]})",
       "c.json#/turnpoints/0/lat"},
      {R"({"type": "fai_triangle", "score": 1, "turnpoints": [{"lat": 45}]})",
       "c.json#/turnpoints/0/lon"},
      {R"({"type": "fai_triangle", "score": 1, "turnpoints": [{"lat": 45, "lon": 7, "time_utc": "noon"}]})",
       "c.json#/turnpoints/0/time_utc"},
      {R"({"type": "fai_triangle", "score": 1, "turnpoints": 3})", "c.json#/turnpoints"},
  };
  for (const Case& c : cases) {
    try {
      parse_claim(c.text, "c.json");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.where(), c.where) << c.text << ": " << e.what();
    }
  }
  // Parsed, but wrong for the rule set: an unknown type, too few turnpoints.
  const IgcFile igc = parse_igc(flight_igc({at(0, 0), at(10, 0), at(5, 8), at(0.2, 0)}), "t.igc");
  const model::XcScore score = score_flight(igc, rules);
  for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
           {R"({"type": "rectangle", "score": 1})", "c.json#/type"},
           {R"({"type": "fai_triangle", "score": 1, "turnpoints": [{"lat": 46, "lon": 7}],
                "closing": [{"lat": 46, "lon": 7}, {"lat": 46, "lon": 7}]})",
            "c.json#/turnpoints"}}) {
    try {
      check_claim(igc, rules, parse_claim(text, "c.json"), score);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.where(), where) << e.what();
    }
  }
}

}  // namespace
}  // namespace optiline::xc
