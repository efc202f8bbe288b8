#pragma once
/** The ground under a scored flight (design note src/xc/README.md, "Terrain"): which elevation
 *  rasters were used, how many fixes had a ground height, and the take-off and landing heights
 *  above the ground. Written by xc::check_terrain, read by the summary, the report and the
 *  barogram plate. The per-fix ground heights are in XcTrack::ground_m. */
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/json.hpp"

namespace optiline::model {

/** A fix more than this under the terrain counts as below the ground, m (GNSS altitude and DEM
 *  errors, and the geoid-ellipsoid gap of about 50 m in the Alps, stay within it). */
constexpr double kXcBelowGroundM = 60;

/** A fix (take-off or landing) against the ground under it. */
struct XcGroundAt {
  std::optional<double> ground_m;        ///< ground height under the fix, m (null: unknown)
  std::optional<double> above_ground_m;  ///< the fix's altitude minus the ground, m
};
OPTILINE_JSON_TYPE(XcGroundAt, ground_m, above_ground_m)

/** The terrain check of a flight; `files` empty means none was given and `skipped` says what
 *  that leaves out. */
struct XcTerrainCheck {
  std::vector<std::string> files;       ///< elevation rasters, in the order given (empty: none)
  std::string skipped;                  ///< what was not evaluated and why ("" with a terrain)
  std::int64_t fixes = 0;               ///< fixes of the scored track
  std::int64_t fixes_outside = 0;       ///< fixes under no tile (ground unknown)
  std::int64_t fixes_no_data = 0;       ///< fixes over a no-data cell (ground unknown)
  std::int64_t fixes_below_ground = 0;  ///< fixes more than kXcBelowGroundM under the ground
  std::optional<double> min_above_ground_m;  ///< lowest height above ground in flight, m
  XcGroundAt takeoff, landing;               ///< the scored flight's take-off and landing fixes
};
OPTILINE_JSON_TYPE(XcTerrainCheck, files, skipped, fixes, fixes_outside, fixes_no_data,
                   fixes_below_ground, min_above_ground_m, takeoff, landing)

}  // namespace optiline::model
