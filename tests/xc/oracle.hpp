#pragma once
// Test oracle for the XC solver: exhaustive enumeration of every candidate with brute-force
// track queries (distance matrix, prefix/suffix closing table), scored by the same candidate
// functions as the solver, so solver score == oracle score is an exact comparison.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "xc/candidate.hpp"
#include "xc/rules.hpp"

namespace optiline::xc::test {

/** The default flight's fixes of the peer's flight `file` (under OPTILINE_SHARED_DIR), thinned to
 *  at most `keep` evenly spaced fixes (thin_indices); empty when the peer's files are not there. */
std::vector<geo::LatLon> peer_flight(const std::string& file,
                                     std::size_t keep = std::numeric_limits<std::size_t>::max());

/** Track queries answered by brute force from O(n^2) tables (n up to ~1000). */
class BruteQueries final : public TrackQueries {
 public:
  BruteQueries(std::vector<geo::LatLon> track, geo::EarthModel model);
  std::int64_t size() const override { return static_cast<std::int64_t>(pts_.size()); }
  geo::LatLon latlon(std::int64_t i) const override { return pts_[i]; }
  double distance_km(geo::LatLon a, geo::LatLon b) override;
  double distance_km(std::int64_t i, std::int64_t j) override { return d_[i * n_ + j]; }
  std::pair<double, std::int64_t> furthest_before(std::int64_t t) override { return fb_[t]; }
  std::pair<double, std::int64_t> furthest_after(std::int64_t t) override { return fe_[t]; }
  ClosingPair closing(std::int64_t b, std::int64_t a) override;

 private:
  std::vector<geo::LatLon> pts_;
  geo::EarthModel model_;
  std::int64_t n_;
  std::vector<double> d_;
  std::vector<std::pair<double, std::int64_t>> fb_, fe_;
  std::vector<ClosingPair> gap_;  // gap_[b * n + a]: min over s <= b, e >= a
};

/** The exhaustive best of each type of `rules` (parallel to rules.types). */
std::vector<CandidateScore> oracle_best(const RuleSet& rules, BruteQueries& q);

/** Scores a candidate's fixes again under `type` (validity check of a reported solution). */
CandidateScore rescore(const RuleSet& rules, const FlightType& type, TrackQueries& q,
                       const CandidateScore& c);

/** Deterministic synthetic tracks (km-scale shapes around 45N 6E): name -> fixes. */
std::vector<std::pair<const char*, std::vector<geo::LatLon>>> synthetic_tracks(std::size_t n);

}  // namespace optiline::xc::test
