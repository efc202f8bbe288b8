#pragma once
/** The airspace check of a scored flight's track (design note src/xc/AIRSPACE.md): which
 *  airspaces the fixes lie in, horizontally (even-odd rule on the densified boundary) and
 *  vertically (AMSL against the GNSS altitude, FL against the pressure altitude, AGL against a
 *  terrain when one is given), found through a box index over the track's fix ranges. */
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geo/earth.hpp"
#include "model/xc_airspace.hpp"
#include "model/xc_score.hpp"
#include "xc/openair.hpp"

namespace optiline::xc {

/** The airspaces of one or more OpenAir files. */
struct AirspaceSet {
  std::vector<std::string> files;
  std::vector<Airspace> airspaces;
};

/** Reads every file in order; throws core::InputError "file:line: ..." on a malformed record. */
AirspaceSet read_airspace_files(const std::vector<std::string>& paths);

/** Ground elevation AMSL at a position, m, or none where unknown. AGL/ASFC limits are judged
 *  with it; a check without one skips the airspaces that have such a limit. */
using GroundElevation = std::function<std::optional<double>(geo::LatLon)>;

/** How to check. */
struct AirspaceCheckOptions {
  std::vector<std::string> classes;  ///< keep only these AC classes or AY types
                                     ///< (case-insensitive); empty: all
  GroundElevation ground;            ///< terrain for AGL limits (empty: none)
};

/** True when `a` passes the class/type filter. */
bool airspace_selected(const Airspace& a, const std::vector<std::string>& classes);

/** Checks `track` (a score's XcTrack, fixes of date `date`) against `set`. Altitude
 *  substitutions (no pressure altitude, no GNSS altitude) are added to `diagnostics`. */
model::XcAirspaceCheck check_airspace(const AirspaceSet& set, const model::XcTrack& track,
                                      const std::string& date, const AirspaceCheckOptions& options,
                                      std::vector<model::XcDiagnostic>& diagnostics);

/** Runs check_airspace on a score's own track and date, storing the result in it. */
void check_score_airspace(model::XcScore& score, const AirspaceSet& set,
                          const AirspaceCheckOptions& options);

/** Splits "R,P, ctr" into its trimmed, non-empty names. */
std::vector<std::string> split_class_list(const std::string& text);

}  // namespace optiline::xc
