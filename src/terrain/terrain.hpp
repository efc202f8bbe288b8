#pragma once
/** Terrain: the ground height under a WGS84 point, from one or more elevation rasters (tiles),
 *  bilinear between cell centres, across the seams of tiles cut from one grid.
 *  Design note: src/terrain/README.md (what is read, CRS, no-data, tiles, vertical datum). */
#include <string>
#include <vector>

#include "core/local_projection.hpp"
#include "terrain/raster.hpp"

namespace optiline::terrain {

/** What a height query found. */
enum class HeightStatus {
  kHeight,   ///< a height: all four cells around the point hold data
  kNoData,   ///< the point is on the terrain but a cell it needs is no data
  kOutside,  ///< no tile covers the point
};

/** A height query's answer: `height_m` is meaningful only when `status` is kHeight. */
struct HeightAnswer {
  HeightStatus status = HeightStatus::kOutside;  ///< what was found
  double height_m = 0;           ///< ground height, metres, in the raster's vertical datum
  const Raster* tile = nullptr;  ///< the tile that answered (null when kOutside)
};

/** Heights from a list of tiles; the first tile (in the order given) covering a point answers. */
class Terrain {
 public:
  /** Reads every file (Raster's errors: core::InputError naming the file); at least one.
   *  `band` (1-based) is the band every tile's heights are read from. */
  explicit Terrain(const std::vector<std::string>& paths, int band = 1);

  /** Height at WGS84 (lat, lon), degrees. */
  HeightAnswer height(double lat_deg, double lon_deg) const;
  /** Height at (x, y) km east and north in a local frame (the ski course's). */
  HeightAnswer height(const core::LocalProjection& frame, double x_km, double y_km) const;
  /** Height at (lat, lon), or core::InputError naming the tile file(s), `place` (what needs the
   *  height, e.g. "gate 3") and the point when it is no data or outside every tile. */
  double require_height_m(double lat_deg, double lon_deg, const std::string& place) const;

  /** The tiles, in the order given. */
  const std::vector<Raster>& tiles() const noexcept { return tiles_; }

 private:
  struct Neighbour {  // a tile whose cells line up with this one's: its cell = ours + offset
    std::size_t tile;
    long dcol, drow;
  };
  HeightAnswer bilinear(std::size_t tile, const GridPoint& at) const;
  bool cell_m(std::size_t tile, long col, long row, double& height_m) const;

  std::vector<Raster> tiles_;
  std::vector<std::vector<Neighbour>> neighbours_;  // per tile
};

}  // namespace optiline::terrain
