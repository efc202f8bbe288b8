#include "oracle.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "xc/flight_detect.hpp"
#include "xc/free_flight_dp.hpp"
#include "xc/igc_parser.hpp"

namespace optiline::xc::test {

std::vector<geo::LatLon> peer_flight(const std::string& file, std::size_t keep) {
  const std::filesystem::path p =
      std::filesystem::path(OPTILINE_SHARED_DIR) / "peers/igc-xc-score/flights" / file;
  if (!std::filesystem::exists(p)) return {};
  const IgcFile igc = read_igc(p);
  const FlightDetection detected = detect_flights(igc);
  const FlightSegment seg = detected.flights[detected.default_flight];
  const auto n = static_cast<std::int64_t>(seg.last - seg.first + 1);
  std::vector<geo::LatLon> out;
  for (std::int64_t i : thin_indices(n, static_cast<std::int64_t>(std::min<std::size_t>(
                                            keep, static_cast<std::size_t>(n))))) {
    const Fix& f = igc.fixes[seg.first + static_cast<std::size_t>(i)];
    out.push_back({f.lat_deg, f.lon_deg});
  }
  return out;
}

BruteQueries::BruteQueries(std::vector<geo::LatLon> track, geo::EarthModel model)
    : pts_(std::move(track)), model_(model), n_(static_cast<std::int64_t>(pts_.size())) {
  d_.assign(n_ * n_, 0.0);
  for (std::int64_t i = 0; i < n_; ++i) {
    for (std::int64_t j = i + 1; j < n_; ++j) {
      d_[i * n_ + j] = d_[j * n_ + i] = geo::distance_km(model_, pts_[i], pts_[j]);
    }
  }
  fb_.assign(n_, {0.0, 0});
  fe_.assign(n_, {0.0, 0});
  for (std::int64_t t = 0; t < n_; ++t) {
    fb_[t] = {0.0, t};
    for (std::int64_t s = 0; s <= t; ++s) {
      if (d_[s * n_ + t] > fb_[t].first) fb_[t] = {d_[s * n_ + t], s};
    }
    fe_[t] = {0.0, t};
    for (std::int64_t e = t; e < n_; ++e) {
      if (d_[t * n_ + e] > fe_[t].first) fe_[t] = {d_[t * n_ + e], e};
    }
  }
  // gap[b][a] = min(d(b, a), gap[b-1][a], gap[b][a+1]) for b < a.
  gap_.assign(n_ * n_, ClosingPair{});
  for (std::int64_t b = 0; b < n_; ++b) {
    for (std::int64_t a = n_ - 1; a > b; --a) {
      ClosingPair best{d_[b * n_ + a], b, a};
      if (b > 0 && gap_[(b - 1) * n_ + a].gap_km < best.gap_km) best = gap_[(b - 1) * n_ + a];
      if (a + 1 < n_ && gap_[b * n_ + a + 1].gap_km < best.gap_km) best = gap_[b * n_ + a + 1];
      gap_[b * n_ + a] = best;
    }
  }
}

double BruteQueries::distance_km(geo::LatLon a, geo::LatLon b) {
  return geo::distance_km(model_, a, b);
}

ClosingPair BruteQueries::closing(std::int64_t b, std::int64_t a) {
  if (a <= b) return {0.0, a, a};
  return gap_[b * n_ + a];
}

std::vector<CandidateScore> oracle_best(const RuleSet& rules, BruteQueries& q) {
  const std::int64_t n = q.size();
  std::vector<CandidateScore> best(rules.types.size());
  const auto offer = [&](std::size_t t, CandidateScore c) {
    if (c.valid && (!best[t].valid || c.score > best[t].score)) best[t] = std::move(c);
  };
  for (std::size_t t = 0; t < rules.types.size(); ++t) {
    const FlightType& ty = rules.types[t];
    switch (ty.kind) {
      case FlightKind::kOpenDistance:
      case FlightKind::kTriangle:
        for (std::int64_t a = 0; a < n; ++a) {
          for (std::int64_t b = a; b < n; ++b) {
            for (std::int64_t c = b; c < n; ++c) {
              // Skip only what provably cannot beat the best so far: the unrounded sum of the
              // raw legs (no penalty, no cylinders) times the multiplier, plus more than any
              // rounding can add (half a unit per leg and for the final rounding, at most 0.1).
              const double raw =
                  ty.kind == FlightKind::kOpenDistance
                      ? q.furthest_before(a).first + q.distance_km(a, b) + q.distance_km(b, c) +
                            q.furthest_after(c).first
                      : q.distance_km(a, b) + q.distance_km(b, c) + q.distance_km(c, a);
              if (best[t].valid && (raw + 0.03) * ty.multiplier + 0.1 < best[t].score) continue;
              if (ty.kind == FlightKind::kTriangle && ty.min_leg_fraction > 0) {
                // a leg rounds up by at most 0.005 and the distance down by at most 0.07
                const double shortest =
                    std::min({q.distance_km(a, b), q.distance_km(b, c), q.distance_km(c, a)});
                if (shortest + 0.005 < ty.min_leg_fraction * (raw - 0.07)) continue;
              }
              offer(t, ty.kind == FlightKind::kOpenDistance
                           ? score_open(rules, ty, q, a, b, c)
                           : score_triangle(rules, ty, q, a, b, c));
            }
          }
        }
        break;
      case FlightKind::kOutAndReturn2:
        for (std::int64_t a = 0; a < n; ++a) {
          for (std::int64_t b = a; b < n; ++b) offer(t, score_out_and_return2(rules, ty, q, a, b));
        }
        break;
      case FlightKind::kOutAndReturn1: {
        const double limit = closing_limit_km(rules, ty, 0);
        for (std::int64_t s = 0; s < n; ++s) {
          for (std::int64_t e = s; e < n; ++e) {
            if (q.distance_km(s, e) > limit) continue;  // cannot close: skip the inner loop
            for (std::int64_t m = s; m <= e; ++m)
              offer(t, score_out_and_return1(rules, ty, q, s, m, e));
          }
        }
        break;
      }
    }
  }
  return best;
}

CandidateScore rescore(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                       const CandidateScore& c) {
  switch (type.kind) {
    case FlightKind::kOpenDistance:
      return score_open(rules, type, q, c.tp[0], c.tp[1], c.tp[2]);
    case FlightKind::kTriangle:
      return score_triangle(rules, type, q, c.tp[0], c.tp[1], c.tp[2]);
    case FlightKind::kOutAndReturn2:
      return score_out_and_return2(rules, type, q, c.tp[0], c.tp[1]);
    case FlightKind::kOutAndReturn1:
      return score_out_and_return1(rules, type, q, c.start, c.tp[0], c.finish);
  }
  return {};
}

std::vector<std::pair<const char*, std::vector<geo::LatLon>>> synthetic_tracks(std::size_t n) {
  std::vector<std::pair<const char*, std::vector<geo::LatLon>>> out;
  const geo::LatLon origin{45.0, 6.0};
  const double km_lat = 1 / 111.2, km_lon = 1 / (111.2 * std::cos(45.0 * 3.14159265358979 / 180));
  const auto at = [&](double east_km, double north_km) {
    return geo::LatLon{origin.lat_deg + north_km * km_lat, origin.lon_deg + east_km * km_lon};
  };
  std::mt19937_64 rng(20261212);  // fixed seed: the tracks are part of the test
  std::normal_distribution<double> noise(0.0, 0.15);
  {  // a closed triangle of ~30 km with thermalling noise, returning near the start
    std::vector<geo::LatLon> t;
    const double vx[] = {0, 9, 4, 0.3}, vy[] = {0, 2, 8, 0.2};
    for (std::size_t i = 0; i < n; ++i) {
      const double u = 3.0 * static_cast<double>(i) / static_cast<double>(n - 1);
      const std::size_t k = std::min<std::size_t>(2, static_cast<std::size_t>(u));
      const double f = u - static_cast<double>(k);
      t.push_back(at(vx[k] + (vx[k + 1] - vx[k]) * f + noise(rng),
                     vy[k] + (vy[k + 1] - vy[k]) * f + noise(rng)));
    }
    out.emplace_back("triangle", std::move(t));
  }
  {  // out and return, finish within a few hundred metres of the start
    std::vector<geo::LatLon> t;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1);
      const double x = u <= 1 ? 12 * u : 12 * (2 - u);
      t.push_back(at(x + noise(rng), 0.5 * x * (u <= 1 ? 1 : 0.97) + noise(rng)));
    }
    out.emplace_back("out-and-return", std::move(t));
  }
  {  // a random walk (no structure: many near-ties)
    std::vector<geo::LatLon> t;
    double x = 0, y = 0;
    std::normal_distribution<double> step(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      x += step(rng);
      y += step(rng);
      t.push_back(at(x, y));
    }
    out.emplace_back("random-walk", std::move(t));
  }
  {  // a straight line with small wiggles: a plateau of equal free distances
    std::vector<geo::LatLon> t;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) / static_cast<double>(n - 1);
      t.push_back(at(20 * u, 3 * u + 0.01 * noise(rng)));
    }
    out.emplace_back("straight", std::move(t));
  }
  return out;
}

}  // namespace optiline::xc::test
