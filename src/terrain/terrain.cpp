#include "terrain/terrain.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace optiline::terrain {
namespace {

std::string point_text(double lat_deg, double lon_deg) {
  return "(lat " + core::format_fixed(lat_deg, 6) + ", lon " + core::format_fixed(lon_deg, 6) + ")";
}

// Splits a fractional grid coordinate into the lower cell and the weight of the upper one. On a
// cell centre the pair below is used (weight 1), so a point on a tile's last centre needs no cell
// beyond the tile.
void split(double v, long& lower, double& weight) {
  lower = static_cast<long>(std::floor(v));
  weight = v - static_cast<double>(lower);
  if (weight == 0 && lower > 0) {
    lower -= 1;
    weight = 1;
  }
}

}  // namespace

Terrain::Terrain(const std::vector<std::string>& paths, int band) {
  if (paths.empty()) throw core::InputError("", "terrain needs at least one raster file");
  tiles_.reserve(paths.size());
  for (const std::string& path : paths) tiles_.emplace_back(path, band);
  neighbours_.resize(tiles_.size());
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    for (std::size_t j = 0; j < tiles_.size(); ++j) {
      long dcol = 0, drow = 0;
      if (i != j && tiles_[i].aligned_offset(tiles_[j], dcol, drow)) {
        neighbours_[i].push_back({j, dcol, drow});
      }
    }
  }
}

bool Terrain::cell_m(std::size_t tile, long col, long row, double& height_m) const {
  const auto holds = [](const Raster& r, long c, long w) {
    return c >= 0 && w >= 0 && static_cast<std::size_t>(c) < r.cols() &&
           static_cast<std::size_t>(w) < r.rows();
  };
  if (holds(tiles_[tile], col, row)) {
    height_m = tiles_[tile].cell_m(static_cast<std::size_t>(col), static_cast<std::size_t>(row));
    return true;
  }
  for (const Neighbour& n : neighbours_[tile]) {
    const long c = col + n.dcol, w = row + n.drow;
    if (holds(tiles_[n.tile], c, w)) {
      height_m = tiles_[n.tile].cell_m(static_cast<std::size_t>(c), static_cast<std::size_t>(w));
      return true;
    }
  }
  return false;
}

HeightAnswer Terrain::bilinear(std::size_t tile, const GridPoint& at) const {
  long c0 = 0, r0 = 0;
  double t = 0, u = 0;
  split(at.col, c0, t);
  split(at.row, r0, u);
  double z00 = 0, z10 = 0, z01 = 0, z11 = 0;
  if (!cell_m(tile, c0, r0, z00) || !cell_m(tile, c0 + 1, r0, z10) ||
      !cell_m(tile, c0, r0 + 1, z01) || !cell_m(tile, c0 + 1, r0 + 1, z11)) {
    return {HeightStatus::kOutside, 0, nullptr};
  }
  if (std::isnan(z00) || std::isnan(z10) || std::isnan(z01) || std::isnan(z11)) {
    return {HeightStatus::kNoData, 0, &tiles_[tile]};
  }
  const double h = (1 - u) * ((1 - t) * z00 + t * z10) + u * ((1 - t) * z01 + t * z11);
  return {HeightStatus::kHeight, h, &tiles_[tile]};
}

HeightAnswer Terrain::height(double lat_deg, double lon_deg) const {
  HeightAnswer found;  // kOutside until a tile covers the point
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    GridPoint at;
    if (!tiles_[i].locate(lat_deg, lon_deg, at) || !tiles_[i].covers(at)) continue;
    const HeightAnswer answer = bilinear(i, at);
    if (answer.status == HeightStatus::kHeight) return answer;
    if (answer.status == HeightStatus::kNoData && found.status == HeightStatus::kOutside) {
      found = answer;  // a later tile may still hold data here
    }
  }
  return found;
}

HeightAnswer Terrain::height(const core::LocalProjection& frame, double x_km, double y_km) const {
  double lat_deg = 0, lon_deg = 0;
  frame.inverse(x_km, y_km, lat_deg, lon_deg);
  return height(lat_deg, lon_deg);
}

double Terrain::require_height_m(double lat_deg, double lon_deg, const std::string& place) const {
  const HeightAnswer answer = height(lat_deg, lon_deg);
  if (answer.status == HeightStatus::kHeight) return answer.height_m;
  if (answer.status == HeightStatus::kNoData) {
    throw core::InputError(answer.tile->path(), place + " at " + point_text(lat_deg, lon_deg) +
                                                    " needs a no-data cell of the terrain");
  }
  std::string files;
  for (const Raster& r : tiles_) files += (files.empty() ? "" : ", ") + r.path();
  throw core::InputError(files, place + " at " + point_text(lat_deg, lon_deg) +
                                    " is outside the terrain (no tile covers it)");
}

}  // namespace optiline::terrain
