#include "independent_scorer.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace optiline::xc::indep {
namespace {

std::int64_t pow10(int d) {
  std::int64_t p = 1;
  while (d-- > 0) p *= 10;
  return p;
}

/** num / den rounded half up, for num >= 0, den > 0. */
std::int64_t div_half_up(std::int64_t num, std::int64_t den) { return (2 * num + den) / (2 * den); }

/** A fraction or multiplier as an exact count of millionths (rule files state at most 6 digits). */
std::int64_t ppm(double v) { return std::llround(v * 1e6); }

/** The rule's arithmetic as the README states its encoding (igc-xc-score's, in JavaScript
 *  numbers): each leg rounded half up to the leg decimals; the distance D the sum of the rounded
 *  legs in flight order, rounded to the final decimals (summed as doubles: at an exact .x5 tie
 *  the binary sum decides, as in JavaScript); the closing limit max(fixed, relative x D) rounded
 *  like a leg; the gap over free_km deducted (rounded like a leg) before the multiplier; the
 *  score rounded to the final decimals. Leg shares are compared exactly, as the rule text says
 *  ("the shortest leg at least 28% of the distance"). Legs are counted in units of
 *  10^-leg_decimals km (L), the distance in 10^-final_decimals km (F). */
struct Units {
  const Rules& r;
  std::int64_t per_f = pow10(r.leg_decimals - r.final_decimals);  // L units per F unit
  std::int64_t leg(double km) const { return round_units(km, r.leg_decimals); }
  double km_l(std::int64_t l) const {
    return static_cast<double>(l) / static_cast<double>(pow10(r.leg_decimals));
  }
  double km_f(std::int64_t f) const {
    return static_cast<double>(f) / static_cast<double>(pow10(r.final_decimals));
  }
  /** A leg as scored: rounded, less the cylinder radii (`cut`, L units), never negative. */
  struct Leg {
    std::int64_t rounded = 0, cut = 0;
    std::int64_t units() const { return std::max<std::int64_t>(0, rounded - cut); }
  };
  /** The leg in km as a double, as the encoding holds it: round(d) - cut. */
  double km(Leg l) const { return std::max(0.0, km_l(l.rounded) - km_l(l.cut)); }
  /** D, F units, from the legs in flight order. */
  std::int64_t distance(std::initializer_list<Leg> legs) const {
    std::int64_t sum = 0;
    for (Leg l : legs) sum += l.units();
    if ((sum % per_f) * 2 != per_f) return div_half_up(sum, per_f);  // far from a tie
    double total = 0;
    for (Leg l : legs) total += km(l);
    return round_units(total, r.final_decimals);
  }
  /** D reaches the type's minimum. */
  bool long_enough(const Type& t, std::int64_t d) const {
    return d > 0 && km_f(d) >= t.min_distance_km;
  }
  /** each leg within the type's shares of D. */
  bool shares_ok(const Type& t, std::int64_t d, std::int64_t shortest, std::int64_t longest) const {
    if (t.min_leg_fraction > 0 && shortest * 1000000 < ppm(t.min_leg_fraction) * d * per_f) {
      return false;
    }
    return t.max_leg_fraction <= 0 || longest * 1000000 <= ppm(t.max_leg_fraction) * d * per_f;
  }
  /** the closing limit, km. */
  double limit_km(const Type& t, std::int64_t d) const {
    return km_l(leg(std::max(t.fixed_km, t.relative * km_f(d))));
  }
  /** the score, F units; -1 when it does not close. */
  std::int64_t closed_score(const Type& t, std::int64_t d, double gap_km) const {
    if (gap_km > limit_km(t, d)) return -1;
    const double net = km_f(d) - (gap_km > t.free_km ? km_l(leg(gap_km)) : 0.0);
    if (net <= 0) return -1;
    return round_units(net * t.multiplier, r.final_decimals);
  }
  std::int64_t open_score(const Type& t, std::int64_t d) const {
    return round_units(km_f(d) * t.multiplier, r.final_decimals);
  }
};

}  // namespace

const Type& Rules::type(const std::string& code) const {
  for (const Type& t : types) {
    if (t.code == code) return t;
  }
  throw std::out_of_range("no type " + code + " in " + name);
}

Rules read_rules(const std::string& name) {
  const std::string path = std::string(OPTILINE_SOURCE_DIR) + "/src/xc/rules/" + name + ".json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  const nlohmann::json j = nlohmann::json::parse(in);
  Rules r;
  r.name = j.at("name");
  r.wgs84 = j.at("earth_model") == "wgs84";
  r.leg_decimals = j.at("rounding").at("leg_decimals");
  r.final_decimals = j.at("rounding").at("final_decimals");
  r.position_resolution_min = j.value("position_resolution_min", 0.0);
  for (const auto& t : j.at("types")) {
    Type ty;
    ty.code = t.at("code");
    ty.name = t.at("name");
    ty.kind = t.at("kind");
    ty.multiplier = t.at("multiplier");
    ty.min_leg_fraction = t.value("min_leg_fraction", 0.0);
    ty.max_leg_fraction = t.value("max_leg_fraction", 0.0);
    ty.min_distance_km = t.value("min_distance_km", 0.0);
    ty.cylinder_radius_km = t.value("cylinder_radius_km", 0.0);
    if (t.contains("closing")) {
      ty.fixed_km = t["closing"].value("fixed_km", 0.0);
      ty.relative = t["closing"].value("relative", 0.0);
      ty.free_km = t["closing"].value("free_km", 0.0);
    }
    r.types.push_back(ty);
  }
  return r;
}

double distance_km(const Rules& r, Pos a, Pos b) {
  if (r.wgs84) {
    double s12 = 0;
    GeographicLib::Geodesic::WGS84().Inverse(a.lat, a.lon, b.lat, b.lon, s12);
    return s12 / 1000;
  }
  constexpr double kRad = 3.14159265358979323846 / 180;
  const double h = std::pow(std::sin((b.lat - a.lat) * kRad / 2), 2) +
                   std::cos(a.lat * kRad) * std::cos(b.lat * kRad) *
                       std::pow(std::sin((b.lon - a.lon) * kRad / 2), 2);
  return 2 * 6371.0 * std::asin(std::min(1.0, std::sqrt(h)));
}

double truncate_deg(const Rules& r, double deg) {
  if (r.position_resolution_min <= 0) return deg;
  // whole units of the resolution; a decimal like 30.123' is stored a hair below itself
  const double units = std::floor(std::fabs(deg) * 60 / r.position_resolution_min + 1e-7);
  return std::copysign(units * r.position_resolution_min / 60, deg);
}

std::int64_t round_units(double v, int decimals) {
  if (v < 0) return -round_units(-v, decimals);
  const double scale = static_cast<double>(pow10(decimals));  // exact for decimals <= 22
  const double p = v * scale;
  const double err = std::fma(v, scale, -p);  // v * scale == p + err exactly
  const double fl = std::floor(p);
  const double q = p - fl - 0.5;  // exact: p and fl are within 1 of each other
  // the exact product is above the tie when q > 0, or q == 0 and err >= 0 (a tie rounds up);
  // a nonzero q is at least one ulp of p, larger than |err|
  const bool up = q > 0 || (q == 0 && err >= 0);
  return static_cast<std::int64_t>(fl) + (up ? 1 : 0);
}

Result rescore(const Rules& r, const Type& t, const Points& p) {
  const Units u{r};
  Result out;
  for (std::size_t i = 1; i < p.ix.size(); ++i) {
    if (p.ix[i] < p.ix[i - 1]) {
      out.why = "points out of time order";
      return out;
    }
  }
  const auto d = [&](Pos a, Pos b) { return distance_km(r, a, b); };
  const std::int64_t cyl = u.leg(t.cylinder_radius_km);
  std::vector<Units::Leg> legs;
  std::int64_t dist = 0;  // F units
  if (t.kind == "open_distance") {
    if (p.tp.size() != 3) return out.why = "needs 3 turnpoints", out;
    const double raw[4] = {d(p.start, p.tp[0]), d(p.tp[0], p.tp[1]), d(p.tp[1], p.tp[2]),
                           d(p.tp[2], p.finish)};
    const std::int64_t cut[4] = {cyl, 2 * cyl, 2 * cyl, cyl};
    for (int i = 0; i < 4; ++i) legs.push_back({u.leg(raw[i]), cut[i]});
  } else if (t.kind == "triangle") {
    if (p.tp.size() != 3) return out.why = "needs 3 turnpoints", out;
    for (int i = 0; i < 3; ++i) {
      legs.push_back({u.leg(d(p.tp[i], p.tp[(i + 1) % 3])), 2 * cyl});
    }
  } else if (t.kind == "out_and_return_2") {
    if (p.tp.size() != 2) return out.why = "needs 2 turnpoints", out;
    legs = {{u.leg(d(p.tp[0], p.tp[1])), 0}, {u.leg(d(p.tp[0], p.tp[1])), 0}};
  } else if (t.kind == "out_and_return_1") {
    if (p.tp.size() != 1) return out.why = "needs 1 turnpoint", out;
    // the course turns at the turnpoint and at the lat/lon midpoint of start and finish
    const Pos mid{(p.start.lat + p.finish.lat) / 2, (p.start.lon + p.finish.lon) / 2};
    legs = {{u.leg(d(p.tp[0], mid)), 0}, {u.leg(d(p.tp[0], mid)), 0}};
  } else {
    return out.why = "unknown kind " + t.kind, out;
  }
  for (Units::Leg l : legs) out.legs_km.push_back(u.km(l));
  dist = legs.size() == 4   ? u.distance({legs[0], legs[1], legs[2], legs[3]})
         : legs.size() == 3 ? u.distance({legs[0], legs[1], legs[2]})
                            : u.distance({legs[0], legs[1]});
  out.distance_km = u.km_f(dist);
  if (!u.long_enough(t, dist)) return out.why = "below the minimum distance", out;
  std::int64_t score = 0;
  if (t.kind == "open_distance") {
    score = u.open_score(t, dist);
  } else {
    if (t.kind == "triangle") {
      const std::int64_t lo = std::min({legs[0].units(), legs[1].units(), legs[2].units()});
      const std::int64_t hi = std::max({legs[0].units(), legs[1].units(), legs[2].units()});
      if (!u.shares_ok(t, dist, lo, hi)) return out.why = "a leg outside the type's shares", out;
    }
    out.gap_km = d(p.start, p.finish);
    out.limit_km = u.limit_km(t, dist);
    score = u.closed_score(t, dist, out.gap_km);
    if (score < 0) return out.why = "does not close", out;
  }
  out.score = u.km_f(score);
  out.valid = score > 0;
  if (!out.valid) out.why = "scores nothing";
  return out;
}

Result rescore(const Rules& r, const model::XcSolution& s) {
  const Type& t = r.type(s.type);
  Points p;
  Result bad;
  const auto pos = [](const model::XcPoint& x) { return Pos{x.lat, x.lon}; };
  std::vector<model::XcPoint> tps = s.turnpoints;
  const std::vector<model::XcPoint>& ends = t.kind == "open_distance" ? s.endpoints : s.closing;
  if (ends.size() != 2) return bad.why = "needs a start and a finish", bad;
  if (t.kind == "out_and_return_1") {
    // the second turnpoint is reported as the lat/lon midpoint of start and finish, no fix
    if (tps.size() != 2 || tps[1].fix != -1 ||
        std::fabs(tps[1].lat - (ends[0].lat + ends[1].lat) / 2) > 1e-12 ||
        std::fabs(tps[1].lon - (ends[0].lon + ends[1].lon) / 2) > 1e-12) {
      return bad.why = "the second turnpoint is not the midpoint of start and finish", bad;
    }
    tps.pop_back();
  }
  for (const auto& x : tps) p.tp.push_back(pos(x));
  p.start = pos(ends[0]);
  p.finish = pos(ends[1]);
  p.ix.push_back(ends[0].fix);
  for (const auto& x : tps) p.ix.push_back(x.fix);
  p.ix.push_back(ends[1].fix);
  return rescore(r, t, p);
}

std::vector<double> exhaustive_best(const Rules& r, const std::vector<std::string>& codes,
                                    const std::vector<Pos>& track) {
  using Leg = Units::Leg;
  const Units u{r};
  const std::size_t n = track.size();
  std::vector<double> raw(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      raw[i * n + j] = raw[j * n + i] = distance_km(r, track[i], track[j]);
    }
  }
  std::vector<std::int64_t> leg(n * n);
  for (std::size_t k = 0; k < n * n; ++k) leg[k] = u.leg(raw[k]);
  // gap[a * n + c]: min over s <= a, e >= c of d(s, e) (a <= c)
  std::vector<double> gap(n * n, std::numeric_limits<double>::infinity());
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t c = n; c-- > a;) {
      double g = raw[a * n + c];
      if (a > 0) g = std::min(g, gap[(a - 1) * n + c]);
      if (c + 1 < n) g = std::min(g, gap[a * n + c + 1]);
      gap[a * n + c] = g;
    }
  }
  std::vector<double> best(codes.size(), 0.0);
  for (std::size_t k = 0; k < codes.size(); ++k) {
    const Type& t = r.type(codes[k]);
    const std::int64_t cyl = u.leg(t.cylinder_radius_km);
    const auto at = [&](std::size_t i, std::size_t j, std::int64_t c) {
      return Leg{leg[i * n + j], c};
    };
    std::int64_t b = 0;
    if (t.kind == "open_distance") {
      // the furthest start before t1 and finish after t3, then the best middle per t2: O(n^2)
      std::vector<Leg> in(n), out(n);
      for (std::size_t t1 = 0; t1 < n; ++t1) {
        for (std::size_t s = 0; s <= t1; ++s) {
          if (leg[s * n + t1] > in[t1].rounded) in[t1] = at(s, t1, cyl);
        }
        in[t1].cut = cyl;
        for (std::size_t e = t1; e < n; ++e) {
          if (leg[t1 * n + e] > out[t1].rounded) out[t1] = at(t1, e, cyl);
        }
        out[t1].cut = cyl;
      }
      std::int64_t best_sum = 0;
      for (std::size_t t2 = 0; t2 < n; ++t2) {
        std::int64_t lft = 0, rgt = 0;
        for (std::size_t t1 = 0; t1 <= t2; ++t1) {
          lft = std::max(lft, in[t1].units() + at(t1, t2, 2 * cyl).units());
        }
        for (std::size_t t3 = t2; t3 < n; ++t3) {
          rgt = std::max(rgt, at(t2, t3, 2 * cyl).units() + out[t3].units());
        }
        best_sum = std::max(best_sum, lft + rgt);
      }
      // D is monotone in the sum of the legs, except that at a .x5 tie the double sum of the
      // legs decides: then every candidate with that sum is tried.
      std::int64_t d = u.distance({Leg{best_sum, 0}});
      if (best_sum % u.per_f * 2 == u.per_f) {
        d = best_sum / u.per_f;  // rounded down, unless a candidate's double sum rounds up
        for (std::size_t t1 = 0; t1 < n; ++t1) {
          for (std::size_t t2 = t1; t2 < n; ++t2) {
            const Leg l1 = at(t1, t2, 2 * cyl);
            for (std::size_t t3 = t2; t3 < n; ++t3) {
              const Leg l2 = at(t2, t3, 2 * cyl);
              if (in[t1].units() + l1.units() + l2.units() + out[t3].units() == best_sum) {
                d = std::max(d, u.distance({in[t1], l1, l2, out[t3]}));
              }
            }
          }
        }
      }
      if (u.long_enough(t, d)) b = u.open_score(t, d);
    } else if (t.kind == "triangle") {
      continue;  // all triangle types together, below
    } else if (t.kind == "out_and_return_2") {
      for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t c = a; c < n; ++c) {
          const std::int64_t d = u.distance({at(a, c, 0), at(a, c, 0)});
          if (u.long_enough(t, d)) b = std::max(b, u.closed_score(t, d, gap[a * n + c]));
        }
      }
    } else if (t.kind == "out_and_return_1") {
      const double widest = std::max(t.fixed_km, t.relative * 1e5);
      for (std::size_t s = 0; s < n; ++s) {
        for (std::size_t e = s; e < n; ++e) {
          if (raw[s * n + e] > widest) continue;
          const Pos mid{(track[s].lat + track[e].lat) / 2, (track[s].lon + track[e].lon) / 2};
          const double to_mid = distance_km(r, track[s], mid);
          for (std::size_t m = s; m <= e; ++m) {
            // d(m, mid) <= d(m, s) + d(s, mid): skip what cannot beat the best
            const Leg ub{u.leg(raw[m * n + s] + to_mid + 1e-9), 0};
            if (u.open_score(t, u.distance({ub, ub})) <= b) continue;
            const Leg lm{u.leg(distance_km(r, track[m], mid)), 0};
            const std::int64_t d = u.distance({lm, lm});
            if (u.long_enough(t, d)) b = std::max(b, u.closed_score(t, d, raw[s * n + e]));
          }
        }
      }
    }
    best[k] = u.km_f(std::max<std::int64_t>(0, b));
  }
  // Triangles: every triple t1 <= t2 <= t3 once, each triangle type checked on it.
  std::vector<std::size_t> tri;
  for (std::size_t k = 0; k < codes.size(); ++k) {
    if (r.type(codes[k]).kind == "triangle") tri.push_back(k);
  }
  if (tri.empty()) return best;
  std::vector<std::int64_t> b(tri.size(), 0);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t c = a; c < n; ++c) {
      const double g = gap[a * n + c];
      const std::int64_t* from_a = &leg[a * n];
      const std::int64_t* from_c = &leg[c * n];
      for (std::size_t q = 0; q < tri.size(); ++q) {
        const Type& t = r.type(codes[tri[q]]);
        // skip sums that cannot beat the type's best (D x m) or reach its minimum distance,
        // with a unit of slack for the rounding
        const double need = std::max(b[q] > 0 ? (u.km_f(b[q]) - u.km_f(1)) / t.multiplier : 0.0,
                                     t.min_distance_km - u.km_f(1));
        const std::int64_t cyl2 = 2 * u.leg(t.cylinder_radius_km);
        const Leg lca{leg[c * n + a], cyl2};
        for (std::size_t mid = a; mid <= c; ++mid) {
          const Leg l1{from_a[mid], cyl2}, l2{from_c[mid], cyl2};
          const std::int64_t sum = l1.units() + l2.units() + lca.units();
          if (u.km_l(sum) < need) continue;
          const std::int64_t d = u.distance({l1, l2, lca});
          if (u.open_score(t, d) <= b[q] || !u.long_enough(t, d)) continue;
          const std::int64_t lo = std::min({l1.units(), l2.units(), lca.units()});
          const std::int64_t hi = std::max({l1.units(), l2.units(), lca.units()});
          if (!u.shares_ok(t, d, lo, hi)) continue;
          b[q] = std::max(b[q], u.closed_score(t, d, g));
        }
      }
    }
  }
  for (std::size_t q = 0; q < tri.size(); ++q) best[tri[q]] = u.km_f(b[q]);
  return best;
}

}  // namespace optiline::xc::indep
