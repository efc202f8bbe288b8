#pragma once
/** Scoring rule sets as data (src/xc/README.md §Rule sets): flight types with multiplier, closing
 *  rule, leg-fraction limits, minimum distance, cylinders, rounding and the earth model. Rule files
 *  are JSON ("optiline-xc-rules/1"); the built-in ones are embedded in the executable and a league
 *  may add its own file without recompiling. */
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "geo/earth.hpp"
#include "model/xc_score.hpp"

namespace optiline::xc {

/** The geometry of a flight type (defined in the model, which carries it to the renderer). */
using FlightKind = model::XcFlightKind;

/** The closing rule of a closed type: limit = round(max(fixed_km, relative * distance)),
 *  penalty = round(gap) when gap > free_km, else 0. */
struct ClosingRule {
  double fixed_km = 0;  ///< gap always accepted, km
  double relative = 0;  ///< gap accepted as a fraction of the scoring distance
  double free_km = 0;   ///< gap that is not deducted, km
};

/** One flight type of a rule set. */
struct FlightType {
  std::string code;  ///< e.g. free_flight, flat_triangle, fai_triangle (unique in the set)
  std::string name;  ///< display name, e.g. "FAI Triangle"
  FlightKind kind = FlightKind::kOpenDistance;
  double multiplier = 1;
  double min_leg_fraction = 0;    ///< shortest leg >= this share of the distance (FAI: 0.28)
  double max_leg_fraction = 0;    ///< longest leg <= this share (0: no limit; UK flat: 0.45)
  double min_distance_km = 0;     ///< scoring distance below this scores nothing, km
  double cylinder_radius_km = 0;  ///< turnpoint cylinder radius (legs reduced by it), km
  ClosingRule closing;            ///< closed kinds only

  /** Whether a scoring distance scores at all under this type (the one home of the rule:
   *  the scorer's candidates and the claim check both ask it). */
  bool scores_distance(double distance_km) const {
    return distance_km > 0 && distance_km >= min_distance_km;
  }
};

/** A whole rule set. */
struct RuleSet {
  std::string name;         ///< canonical lower-case name, e.g. "xcontest"
  std::string title;        ///< e.g. "XContest (world, paragliding)"
  std::string version;      ///< the rule edition encoded, e.g. "2024"
  std::string source;       ///< where the rules come from (document, URL)
  std::string source_date;  ///< date of that source (ISO)
  std::string notes;        ///< what the encoding chose where sources disagree
  geo::EarthModel earth = geo::EarthModel::kFaiSphere;
  int leg_decimals = 2;    ///< each leg (and a deducted gap) rounded to this many decimals, km
  int final_decimals = 2;  ///< distance and score rounded to this many decimals
  /** Positions are scored at this resolution, arc minutes, truncating finer digits (0.001:
   *  the B record's own precision, ignoring the LAD/LOD extensions); 0 keeps every digit. */
  double position_resolution_min = 0;
  std::vector<FlightType> types;
  std::string origin;  ///< "builtin:<name>" or the file it was read from
};

/** Parses a rule file's text; `path` names it in errors. Throws core::InputError naming the
 *  field by JSON pointer ("path#/types/2/multiplier: ..."). */
RuleSet parse_rules(std::string_view json_text, const std::string& path);

/** Loads a built-in rule set by name (case-insensitive: xcontest, ffvl, fai, fai-cylinders,
 *  fai-oar, fai-oar2, xcleague) or a rule file by path (anything ending in .json or holding a
 *  '/'). Throws OptionError(kRules) for an unknown name, core::InputError for a bad file. */
RuleSet load_rules(const std::string& name_or_path);

/** Names of the built-in rule sets, in a fixed order. */
std::vector<std::string> builtin_rule_names();

/** round_to's general case (negative values, decimals outside 0..6, huge values, and products
 *  within 1e-6 of a .5 boundary); round_to itself handles the rest inline. */
double round_to_general(double value, int decimals) noexcept;

/** Rounds half up (away from zero) to `decimals` decimals, as JavaScript's toFixed does on the
 *  double's exact value; monotone, which the solver's bounds rely on. The bounds of the search
 *  call it several times per node, hence inline: far from a .5 boundary the double product
 *  rounds as the exact value does, and floor of a non-negative double below 2^52 is its
 *  truncation to an integer (exact), so no libm call is needed; the same operations as
 *  round_to_general, so the same result. */
inline double round_to(double value, int decimals) noexcept {
  static constexpr double kPow10[] = {1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0, 1000000.0};
  if (!(value >= 0) || decimals < 0 || decimals > 6) return round_to_general(value, decimals);
  const double pd = kPow10[decimals];
  const double vd = value * pd;
  if (!(vd < 0x1p52)) return round_to_general(value, decimals);
  const double fr = vd - static_cast<double>(static_cast<std::int64_t>(vd));
  if (!(std::fabs(fr - 0.5) > 1e-6)) return round_to_general(value, decimals);
  return static_cast<double>(static_cast<std::int64_t>(vd + 0.5)) / pd;
}

}  // namespace optiline::xc
