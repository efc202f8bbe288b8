#pragma once
/** An independent XC re-scorer for the tests: written from the rule files' text (the files in
 *  src/xc/rules, read here with nlohmann::json, not by src/xc/rules.cpp) and src/xc/README.md,
 *  sharing no scoring code with src/xc. Distances: haversine on R = 6371.0 km or Karney's geodesic
 *  on WGS84 (GeographicLib); positions truncated to the rule's resolution; each leg rounded half up
 *  to the rule's leg decimals on the double's exact decimal expansion; every later step (sum, final
 *  rounding, leg shares, closing limit, deduction, multiplier) in exact integer arithmetic on those
 *  rounded units, as the rule text states it. */
#include <cstdint>
#include <string>
#include <vector>

#include "model/xc_score.hpp"

namespace optiline::xc::indep {

/** A position, degrees. */
struct Pos {
  double lat = 0, lon = 0;
};

/** One flight type as the rule file states it. */
struct Type {
  std::string code, name, kind;  ///< kind: open_distance | triangle | out_and_return_1 | _2
  double multiplier = 1, min_leg_fraction = 0, max_leg_fraction = 0, min_distance_km = 0;
  double cylinder_radius_km = 0, fixed_km = 0, relative = 0, free_km = 0;
};

/** A rule file as written. */
struct Rules {
  std::string name;
  bool wgs84 = false;
  int leg_decimals = 2, final_decimals = 2;
  double position_resolution_min = 0;
  std::vector<Type> types;
  /** The type with this code (throws std::out_of_range). */
  const Type& type(const std::string& code) const;
};

/** Reads src/xc/rules/<name>.json. */
Rules read_rules(const std::string& name);

/** Distance under the rule's earth model, km. */
double distance_km(const Rules& r, Pos a, Pos b);
/** A coordinate truncated to the rule's position resolution (degrees). */
double truncate_deg(const Rules& r, double deg);
/** `v` rounded half up (on its exact binary value) in units of 10^-decimals. */
std::int64_t round_units(double v, int decimals);

/** The points of a solution, in flight order. */
struct Points {
  std::vector<Pos> tp;           ///< turnpoints (OAR1: the one turnpoint)
  Pos start{}, finish{};         ///< open: start/finish; closed: the closing pair
  std::vector<std::int64_t> ix;  ///< fix indices start, tp..., finish (empty: not checked)
};

/** What the independent re-scorer makes of a solution. */
struct Result {
  bool valid = false;
  std::string why;  ///< why not valid
  double score = 0, distance_km = 0, gap_km = 0, limit_km = 0;
  std::vector<double> legs_km;
};

/** Scores `p` under `t` from the rule text alone. */
Result rescore(const Rules& r, const Type& t, const Points& p);

/** Re-scores a reported solution from its own points (fix indices must be in time order). */
Result rescore(const Rules& r, const model::XcSolution& s);

/** The exhaustive best score of every type of `types` on `track` (positions as given: the
 *  caller truncates), 0 where none is valid. O(n^3) for triangles in integer units. */
std::vector<double> exhaustive_best(const Rules& r, const std::vector<std::string>& types,
                                    const std::vector<Pos>& track);

}  // namespace optiline::xc::indep
