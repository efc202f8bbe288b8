// The terrain flag of `optiline xc`, `optiline report` and `optiline batch xc` (design note
// src/xc/README.md, "Terrain").
#include "cli/terrain_options.hpp"

#include "batch/content_hash.hpp"
#include "core/atomic_file.hpp"
#include "report/xc_tables.hpp"
#include "xc/terrain_check.hpp"

namespace optiline::cli {
namespace {

constexpr std::size_t kMaxRasterBytes = std::size_t{4} << 30;  // hashed for the batch key only

}  // namespace

void add_terrain_options(CLI::App& app, std::vector<std::string>& files) {
  app.add_option("--terrain", files,
                 "elevation raster GDAL reads (GeoTIFF, ESRI ASCII grid, HGT, VRT, ...; any CRS): "
                 "the ground under every fix, take-off and landing against it, AGL/ASFC airspace "
                 "limits; repeatable for tiles: --terrain A.tif --terrain B.tif");
}

std::shared_ptr<const LoadedTerrain> load_terrain(const std::vector<std::string>& files,
                                                  bool with_key) {
  if (files.empty()) return nullptr;
  auto out = std::make_shared<LoadedTerrain>(LoadedTerrain{terrain::Terrain(files), ""});
  if (with_key) {
    std::string all;
    for (const std::string& f : files) {
      all += batch::sha256_hex(core::read_file(f, kMaxRasterBytes)) + "|";
    }
    out->key = batch::sha256_hex(all);
  }
  return out;
}

void check_ground_and_airspace(model::XcScore& score, const LoadedTerrain* terrain,
                               const LoadedAirspace* airspace) {
  if (terrain != nullptr || !score.terrain) {
    xc::check_score_terrain(score, terrain ? &terrain->terrain : nullptr);
  }
  if (airspace == nullptr) return;
  xc::AirspaceCheckOptions options = airspace->options;
  if (terrain != nullptr) options.ground = xc::ground_elevation(terrain->terrain);
  xc::check_score_airspace(score, airspace->set, options);
}

std::string terrain_summary_text(const model::XcScore& score) {
  if (!score.terrain) return "";
  return "terrain  " + report::xc_terrain_text(score) + "\n";
}

}  // namespace optiline::cli
