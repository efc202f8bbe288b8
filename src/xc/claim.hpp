#pragma once
/** Verifying a pilot's claim (src/xc/README.md §Showing and verifying a score): a flight type,
 *  its points by time or position and the claimed score, checked against the track and the rule
 *  set.
 *
 *  Claim file (JSON, the shape of a solution in the score JSON, plus the claimed score):
 *    { "type": "fai_triangle",               // a type code of the rule set
 *      "turnpoints": [ {"lat": 46.1, "lon": 7.2, "time_utc": "2019-06-03T10:12:30Z"}, ... ],
 *      "closing":   [ {start}, {end} ],       // closed types (triangles, out-and-return)
 *      "endpoints": [ {start}, {finish} ],    // open distance types
 *      "score": 189.65,                       // claimed points
 *      "tolerance_m": 50 }                    // optional (default kDefaultClaimToleranceM)
 *  Every other field of a score-JSON solution (name, legs, fix, igc_line, ...) is accepted and
 *  ignored, so a solution copied from `optiline xc` output plus "score" is a claim.
 *
 *  Checks, each recorded with its figures: every point lies on the track (with `time_utc`: the
 *  fix at that second, within the tolerance of the claimed position; without: a fix within the
 *  tolerance, chosen with the others so that all points stay in time order with the least sum of
 *  offsets, so a fly-by near the closing point is not taken for the landing), the points are in
 * time order, the rule set's leg, distance and closing rules hold, the claim's own score under the
 *  rules equals the claimed score (to 0.005 points), and how far the optimum is above it.
 *
 *  Use from a batch or manifest: read_claim() the file, score_flight() the IGC under the rules,
 *  then check_claim(); XcClaim::valid is the verdict (CLI exit 0 valid, 1 not). */
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/xc_score.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"

namespace optiline::xc {

/** Claimed position to fix distance accepted when the claim states none, m. */
inline constexpr double kDefaultClaimToleranceM = 50;

/** One claimed point. */
struct ClaimPoint {
  double lat_deg = 0, lon_deg = 0;
  std::string time_utc;                       ///< as written in the claim (empty: by position)
  std::string date;                           ///< its date, ISO yyyy-mm-dd (empty: time of day)
  std::optional<std::int64_t> second_of_day;  ///< its UTC time of day, s (when timed)
};

/** A parsed claim file. */
struct Claim {
  std::string path;  ///< where it was read from (for messages)
  std::string type;  ///< flight type code
  std::vector<ClaimPoint> turnpoints, closing, endpoints;
  double score = 0;  ///< claimed points
  double tolerance_m = kDefaultClaimToleranceM;
};

/** Parses claim JSON; `path` names it in errors. Throws core::InputError naming the field by
 *  JSON pointer ("claim.json#/turnpoints/1/lat: expected a number in [-90, 90]"). Times are
 *  ISO 8601 UTC date-times ("2019-06-03T10:12:30Z") or times of day ("10:12:30"). */
Claim parse_claim(std::string_view json_text, const std::string& path);

/** Reads and parses a claim file (size-limited); throws core::InputError. */
Claim read_claim(const std::filesystem::path& path);

/** Verifies `claim` against flight `score.stats.flight` of `igc` (the flight that `score`
 *  scored under `rules`) and the optimum in `score`. Throws core::InputError when the claim
 *  names a type the rule set lacks or has the wrong points for its type; every other failure
 *  (a point off the track, a time of another day, a broken rule, a wrong score) is a check with
 *  ok = false. */
model::XcClaim check_claim(const IgcFile& igc, const RuleSet& rules, const Claim& claim,
                           const model::XcScore& score);

}  // namespace optiline::xc
