#pragma once
/** The terrain flag shared by `optiline xc`, `optiline report` and `optiline batch xc`
 *  (--terrain FILE, repeatable for tiles), and the ground check run before the airspace check
 *  (design note src/xc/README.md, "Terrain"). */
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "cli/airspace_options.hpp"
#include "model/xc_score.hpp"
#include "terrain/terrain.hpp"

namespace optiline::cli {

/** The elevation rasters read, and their identity for batch resume. */
struct LoadedTerrain {
  terrain::Terrain terrain;
  std::string key;  ///< changes when a file's content or the order changes (with_key only)
};

/** Adds --terrain (repeatable) to `app`, bound to `files`. */
void add_terrain_options(CLI::App& app, std::vector<std::string>& files);

/** Reads the rasters (null when none was given); a bad raster is core::InputError naming it.
 *  `with_key` also hashes the files' content for `key` (batch resume). */
std::shared_ptr<const LoadedTerrain> load_terrain(const std::vector<std::string>& files,
                                                  bool with_key = false);

/** The ground check (a score read back with one keeps it when no terrain is given here), then
 *  the airspace check when `airspace` is given, AGL/ASFC limits over the terrain. */
void check_ground_and_airspace(model::XcScore& score, const LoadedTerrain* terrain,
                               const LoadedAirspace* airspace);

/** The terminal summary's terrain line ("" when the score has no terrain check). */
std::string terrain_summary_text(const model::XcScore& score);

}  // namespace optiline::cli
