// Exact candidate scoring (see candidate.hpp for the formulas and their source).
#include "xc/candidate.hpp"

#include <algorithm>

namespace optiline::xc {
namespace {

double leg_round(const RuleSet& r, double km) noexcept { return round_to(km, r.leg_decimals); }
double final_round(const RuleSet& r, double km) noexcept { return round_to(km, r.final_decimals); }

/** Applies the closing rule to a scored distance; false when the gap is too large. */
bool close(const RuleSet& rules, const FlightType& type, double gap_km, CandidateScore& c) {
  const Closing closing = close_flight(rules, type, c.distance_km, gap_km);
  c.closing_km = gap_km;
  c.closing_limit_km = closing.limit_km;
  if (!closing.closed) return false;
  c.penalty_km = closing.penalty_km;
  c.score = closing.score;
  return c.score > 0;
}

/** Closes `c` at the closest start s <= b and finish e >= a; false when it does not close. */
bool close_at_closest(const RuleSet& rules, const FlightType& type, TrackQueries& q, std::int64_t b,
                      std::int64_t a, CandidateScore& c) {
  const ClosingPair cp = q.closing(b, a);
  c.start = cp.start;
  c.finish = cp.finish;
  return close(rules, type, cp.gap_km, c);
}

}  // namespace

bool legs_within_fractions(const FlightType& type, const std::vector<double>& legs_km,
                           double distance_km) noexcept {
  for (double leg : legs_km) {
    if (type.min_leg_fraction > 0 && leg < type.min_leg_fraction * distance_km) return false;
    if (type.max_leg_fraction > 0 && leg > type.max_leg_fraction * distance_km) return false;
  }
  return true;
}

double closing_limit_km(const RuleSet& rules, const FlightType& type, double distance_km) noexcept {
  return leg_round(rules, std::max(type.closing.fixed_km, type.closing.relative * distance_km));
}

Closing close_flight(const RuleSet& rules, const FlightType& type, double distance_km,
                     double gap_km) noexcept {
  Closing c;
  c.limit_km = closing_limit_km(rules, type, distance_km);
  if (gap_km > c.limit_km) return c;
  c.closed = true;
  c.penalty_km = gap_km > type.closing.free_km ? leg_round(rules, gap_km) : 0.0;
  c.score = final_round(rules, (distance_km - c.penalty_km) * type.multiplier);
  return c;
}

geo::LatLon out_and_return_mid(geo::LatLon s, geo::LatLon e) noexcept {
  return {(s.lat_deg + e.lat_deg) / 2, (s.lon_deg + e.lon_deg) / 2};
}

CandidateScore score_open(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                          std::int64_t t1, std::int64_t t2, std::int64_t t3) {
  CandidateScore c;
  const auto [a, s] = q.furthest_before(t1);
  const auto [e, f] = q.furthest_after(t3);
  const double r = type.cylinder_radius_km;
  // Start and finish are points; each turnpoint is a cylinder measured from its edge.
  const double raw[4] = {a, q.distance_km(t1, t2), q.distance_km(t2, t3), e};
  const double cut[4] = {r, 2 * r, 2 * r, r};
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const double leg = std::max(0.0, leg_round(rules, raw[i]) - cut[i]);
    c.legs_km.push_back(leg);
    sum += leg;
  }
  c.distance_km = final_round(rules, sum);
  c.tp = {t1, t2, t3};
  c.start = s;
  c.finish = f;
  if (!type.scores_distance(c.distance_km)) return c;
  c.score = final_round(rules, c.distance_km * type.multiplier);
  c.valid = c.score > 0;
  return c;
}

CandidateScore score_triangle(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                              std::int64_t t1, std::int64_t t2, std::int64_t t3) {
  CandidateScore c;
  const double r2 = 2 * type.cylinder_radius_km;
  const double raw[3] = {q.distance_km(t1, t2), q.distance_km(t2, t3), q.distance_km(t3, t1)};
  double sum = 0;
  for (double d : raw) {
    const double leg = std::max(0.0, leg_round(rules, d) - r2);
    c.legs_km.push_back(leg);
    sum += leg;
  }
  c.distance_km = final_round(rules, sum);
  c.tp = {t1, t2, t3};
  if (!type.scores_distance(c.distance_km)) return c;
  if (!legs_within_fractions(type, c.legs_km, c.distance_km)) return c;
  c.valid = close_at_closest(rules, type, q, t1, t3, c);
  return c;
}

CandidateScore score_out_and_return2(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                                     std::int64_t t1, std::int64_t t2) {
  CandidateScore c;
  const double leg = leg_round(rules, q.distance_km(t1, t2));
  c.legs_km = {leg, leg};
  c.distance_km = final_round(rules, 2 * leg);
  c.tp = {t1, t2};
  if (!type.scores_distance(c.distance_km)) return c;
  c.valid = close_at_closest(rules, type, q, t1, t2, c);
  return c;
}

CandidateScore score_out_and_return1(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                                     std::int64_t s, std::int64_t t, std::int64_t e) {
  CandidateScore c;
  c.mid = out_and_return_mid(q.latlon(s), q.latlon(e));
  const double leg = leg_round(rules, q.distance_km(q.latlon(t), c.mid));
  c.legs_km = {leg, leg};
  c.distance_km = final_round(rules, 2 * leg);
  c.tp = {t};
  c.start = s;
  c.finish = e;
  if (!type.scores_distance(c.distance_km)) return c;
  c.valid = close(rules, type, q.distance_km(s, e), c);
  return c;
}

}  // namespace optiline::xc
