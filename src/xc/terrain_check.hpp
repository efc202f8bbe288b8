#pragma once
/** The ground under a scored flight (design note src/xc/README.md, "Terrain"): the terrain height
 *  under every fix, the take-off and landing against it, and the ground function the airspace
 *  check uses for AGL/ASFC limits. */
#include "model/xc_score.hpp"
#include "terrain/terrain.hpp"
#include "xc/airspace_check.hpp"

namespace optiline::xc {

/** A take-off or landing fix further than this above or below the ground is warned about, m. */
constexpr double kTerminalMismatchM = 100;

/** Fills score.track.ground_m and score.terrain from `terrain`, adding warnings to
 *  score.diagnostics; with none (null), score.terrain says what is skipped. A fix outside every
 *  tile or over no data has an unknown ground (null), counted, not an error. */
void check_score_terrain(model::XcScore& score, const terrain::Terrain* terrain);

/** The airspace check's ground function over `terrain` (none where the height is unknown). The
 *  terrain must outlive it. */
GroundElevation ground_elevation(const terrain::Terrain& terrain);

}  // namespace optiline::xc
