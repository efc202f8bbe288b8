// The ground under a scored flight (design note src/xc/README.md, "Terrain").
#include "xc/terrain_check.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace optiline::xc {
namespace {

constexpr const char* kSkipped =
    "no terrain given (--terrain FILE): the ground under the fixes, the height above ground, "
    "the take-off and landing against the ground and AGL/ASFC airspace limits are not evaluated";

double round_dm(double m) { return std::round(m * 10) / 10; }

/** The ground under `p` and its altitude above it, with a warning beyond kTerminalMismatchM. */
model::XcGroundAt ground_at(const terrain::Terrain& terrain, const model::XcPoint& p,
                            const char* what, std::vector<model::XcDiagnostic>& diagnostics) {
  model::XcGroundAt g;
  const terrain::HeightAnswer h = terrain.height(p.lat, p.lon);
  if (h.status != terrain::HeightStatus::kHeight) return g;
  g.ground_m = round_dm(h.height_m);
  g.above_ground_m = round_dm(p.alt_m - h.height_m);
  if (std::abs(*g.above_ground_m) > kTerminalMismatchM) {
    diagnostics.push_back(
        {p.igc_line, model::XcSeverity::kWarning,
         std::string("terrain: the ") + what + " fix is " +
             core::format_fixed(std::abs(*g.above_ground_m), 0) + " m " +
             (*g.above_ground_m > 0 ? "above" : "below") +
             " the ground of the terrain: a wrong terrain, a vertical datum mismatch (GNSS "
             "ellipsoid against a geoid DEM) or a wrong logger altitude"});
  }
  return g;
}

/** The ground under every fix of the track, with the counts and the lowest height above it. */
void ground_under_fixes(model::XcTrack& t, const terrain::Terrain& terrain,
                        model::XcTerrainCheck& out) {
  const std::size_t n = std::min({t.lat.size(), t.lon.size(), t.alt_m.size()});
  t.ground_m.assign(n, std::nullopt);
  out.fixes = static_cast<std::int64_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const terrain::HeightAnswer h = terrain.height(t.lat[i], t.lon[i]);
    if (h.status == terrain::HeightStatus::kOutside) ++out.fixes_outside;
    if (h.status == terrain::HeightStatus::kNoData) ++out.fixes_no_data;
    if (h.status != terrain::HeightStatus::kHeight) continue;
    t.ground_m[i] = round_dm(h.height_m);
    const double above = t.alt_m[i] - h.height_m;
    if (above < -model::kXcBelowGroundM) ++out.fixes_below_ground;
    if (!out.min_above_ground_m || above < *out.min_above_ground_m) out.min_above_ground_m = above;
  }
  if (out.min_above_ground_m) out.min_above_ground_m = round_dm(*out.min_above_ground_m);
}

}  // namespace

void check_score_terrain(model::XcScore& score, const terrain::Terrain* terrain) {
  model::XcTerrainCheck out;
  if (terrain == nullptr) {
    out.skipped = kSkipped;
    score.track.ground_m.clear();
    score.terrain = std::move(out);
    return;
  }
  for (const terrain::Raster& r : terrain->tiles()) out.files.push_back(r.path());
  ground_under_fixes(score.track, *terrain, out);
  const std::int64_t unknown = out.fixes_outside + out.fixes_no_data;
  if (out.fixes > 0 && unknown == out.fixes) {
    std::string files;
    for (const std::string& f : out.files) files += (files.empty() ? "" : ", ") + f;
    throw core::InputError(files, "the terrain gives no ground height under any of the " +
                                      std::to_string(out.fixes) + " fixes of " + score.file + " (" +
                                      std::to_string(out.fixes_outside) + " outside every tile, " +
                                      std::to_string(out.fixes_no_data) + " over no data)");
  }
  if (unknown > 0) {
    score.diagnostics.push_back(
        {0, model::XcSeverity::kWarning,
         "terrain: " + std::to_string(unknown) + " of " + std::to_string(out.fixes) +
             " fixes have no ground height (" + std::to_string(out.fixes_outside) +
             " outside every tile, " + std::to_string(out.fixes_no_data) +
             " over no data); their ground is null and AGL airspace limits are not judged there"});
  }
  out.takeoff = ground_at(*terrain, score.stats.takeoff, "take-off", score.diagnostics);
  out.landing = ground_at(*terrain, score.stats.landing, "landing", score.diagnostics);
  if (out.fixes_below_ground > 0) {
    score.diagnostics.push_back(
        {0, model::XcSeverity::kWarning,
         "terrain: " + std::to_string(out.fixes_below_ground) + " fixes are more than " +
             core::format_fixed(model::kXcBelowGroundM, 0) +
             " m below the ground of the terrain: a wrong terrain, vertical datum or altitude"});
  }
  score.terrain = std::move(out);
}

GroundElevation ground_elevation(const terrain::Terrain& terrain) {
  return [&terrain](geo::LatLon p) -> std::optional<double> {
    const terrain::HeightAnswer h = terrain.height(p.lat_deg, p.lon_deg);
    if (h.status != terrain::HeightStatus::kHeight) return std::nullopt;
    return h.height_m;
  };
}

}  // namespace optiline::xc
