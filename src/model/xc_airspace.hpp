#pragma once
/** The airspace check of a scored flight (design note src/xc/AIRSPACE.md): which airspaces of
 *  the OpenAir files the track entered, which were skipped and why, and the shapes near the
 *  track for the plates. Written by xc::check_airspace, read by the renderer and the report. */
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/json.hpp"

namespace optiline::model {

/** An airspace the check could not judge, and why (e.g. an AGL limit without a terrain). */
struct XcAirspaceSkip {
  std::string name;    ///< AN record
  std::string reason;  ///< in words
};
OPTILINE_JSON_TYPE(XcAirspaceSkip, name, reason)

/** One airspace the flight entered (inside horizontally and between floor and ceiling). */
struct XcAirspaceViolation {
  std::string name;               ///< AN record
  std::string cls;                ///< AC class (and AY type when given), e.g. "D", "C (TMA)"
  std::string floor;              ///< AL record as written
  std::string ceiling;            ///< AH record as written
  std::string enter_utc;          ///< ISO 8601 time of the first fix inside
  std::string exit_utc;           ///< ISO 8601 time of the last fix inside
  std::int64_t entries = 0;       ///< runs of consecutive fixes inside (outside fixes between)
  std::int64_t fixes_inside = 0;  ///< fixes inside
  std::optional<double> max_vertical_inside_m;  ///< deepest vertical incursion, m: the largest
                                                ///< distance from a fix inside to the nearer
                                                ///< of floor and ceiling (null for GND-UNL)
  double deepest_lat = 0, deepest_lon = 0;      ///< the fix of that incursion, degrees
  std::int64_t deepest_t_s = 0;                 ///< its time, s since 00:00 UTC of the date
  double deepest_alt_m = 0;                     ///< its altitude as compared, m
};
/** Written with the key "class" for `cls` (a C++ keyword). */
inline void to_json(nlohmann::json& j, const XcAirspaceViolation& v) {
  j = {{"name", v.name},
       {"class", v.cls},
       {"floor", v.floor},
       {"ceiling", v.ceiling},
       {"enter_utc", v.enter_utc},
       {"exit_utc", v.exit_utc},
       {"entries", v.entries},
       {"fixes_inside", v.fixes_inside},
       {"max_vertical_inside_m", v.max_vertical_inside_m},
       {"deepest_lat", v.deepest_lat},
       {"deepest_lon", v.deepest_lon},
       {"deepest_t_s", v.deepest_t_s},
       {"deepest_alt_m", v.deepest_alt_m}};
}
inline void from_json(const nlohmann::json& j, XcAirspaceViolation& v) {
  const XcAirspaceViolation d;
  v.name = j.value("name", d.name);
  v.cls = j.value("class", d.cls);
  v.floor = j.value("floor", d.floor);
  v.ceiling = j.value("ceiling", d.ceiling);
  v.enter_utc = j.value("enter_utc", d.enter_utc);
  v.exit_utc = j.value("exit_utc", d.exit_utc);
  v.entries = j.value("entries", d.entries);
  v.fixes_inside = j.value("fixes_inside", d.fixes_inside);
  v.max_vertical_inside_m = j.contains("max_vertical_inside_m")
                                ? j.at("max_vertical_inside_m").get<std::optional<double>>()
                                : std::nullopt;
  v.deepest_lat = j.value("deepest_lat", d.deepest_lat);
  v.deepest_lon = j.value("deepest_lon", d.deepest_lon);
  v.deepest_t_s = j.value("deepest_t_s", d.deepest_t_s);
  v.deepest_alt_m = j.value("deepest_alt_m", d.deepest_alt_m);
}

/** A time span the track spent horizontally inside an airspace, s since 00:00 UTC. */
struct XcAirspaceSpan {
  std::int64_t from_t_s = 0, to_t_s = 0;
};
OPTILINE_JSON_TYPE(XcAirspaceSpan, from_t_s, to_t_s)

/** An airspace near the track as the plates draw it. */
struct XcAirspaceShape {
  std::string name, cls;              ///< as in XcAirspaceViolation
  std::string floor, ceiling;         ///< the file's text
  std::optional<double> floor_m;      ///< floor as an altitude for the barogram, m (FL at
                                      ///< the standard atmosphere; null: ground or AGL)
  std::optional<double> ceiling_m;    ///< ceiling likewise, m (null: unlimited or AGL)
  std::vector<double> lat, lon;       ///< the densified boundary, degrees
  std::vector<XcAirspaceSpan> spans;  ///< when the track was horizontally inside
  bool violated = false;              ///< listed in violations
  bool skipped = false;               ///< listed in skipped
};
OPTILINE_JSON_TYPE(XcAirspaceShape, name, cls, floor, ceiling, floor_m, ceiling_m, lat, lon, spans,
                   violated, skipped)
// (Shapes are the plates' data, not the check's answer: "cls" there, as in the C++.)

/** The whole check. */
struct XcAirspaceCheck {
  std::vector<std::string> files;               ///< OpenAir files read, in order
  std::int64_t airspaces_read = 0;              ///< airspaces in them (before the class filter)
  std::vector<std::string> classes;             ///< the class/type filter (empty: all)
  std::vector<XcAirspaceSkip> skipped;          ///< airspaces the track met but could not be judged
  std::vector<XcAirspaceViolation> violations;  ///< in order of entry time
  std::vector<XcAirspaceShape> shapes;  ///< airspaces whose box meets the track's, for plates
};
OPTILINE_JSON_TYPE(XcAirspaceCheck, files, airspaces_read, classes, skipped, violations, shapes)

}  // namespace optiline::model
