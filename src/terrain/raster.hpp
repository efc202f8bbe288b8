#pragma once
/** One elevation raster (a tile) read whole with GDAL: band 1 as heights in metres, its affine
 *  geotransform, and the transformation from WGS84 lat/lon to its coordinate reference system.
 *  GDAL is opened on the first raster (gdal_library.hpp). Design note: src/terrain/README.md. */
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace optiline::terrain {

/** A point in a raster's grid: column and row counted between cell centres (cell (0, 0)'s
 *  centre is (0, 0)), so bilinear interpolation reads cells floor(col) .. floor(col) + 1. */
struct GridPoint {
  double col = 0;  ///< fractional column, cell centres at integers
  double row = 0;  ///< fractional row, cell centres at integers
};

/** One raster read into memory; no-data cells are held as NaN. Not for concurrent queries: a
 *  GDAL coordinate transformation is not thread-safe. */
class Raster {
 public:
  /** Opens and reads `path`; throws core::InputError naming the file when GDAL cannot read it,
   *  it has no coordinate reference system, no band, or a CRS GDAL cannot reach from WGS84.
   *  `band` (1-based) is the band read as heights; a raster without it is refused. */
  explicit Raster(std::string path, int band = 1);
  ~Raster();
  Raster(Raster&&) noexcept;
  Raster& operator=(Raster&&) noexcept;

  /** The file it was read from. */
  const std::string& path() const noexcept { return path_; }
  /** Number of columns (cells west to east in the grid). */
  std::size_t cols() const noexcept { return cols_; }
  /** Number of rows. */
  std::size_t rows() const noexcept { return rows_; }
  /** Height of cell (col, row), metres; NaN where the cell is no data. */
  double cell_m(std::size_t col, std::size_t row) const noexcept {
    return heights_m_[row * cols_ + col];
  }
  /** Where WGS84 (lat, lon) degrees falls in the grid; false when the CRS transformation fails
   *  there (e.g. far outside a projected CRS's area). */
  bool locate(double lat_deg, double lon_deg, GridPoint& at) const;
  /** Whether `at` lies on the raster's cells (within half a cell of a cell centre). */
  bool covers(const GridPoint& at) const noexcept;
  /** The cell of this raster whose centre is `other`'s cell (col, row) centre, when both grids
   *  share CRS, cell size and orientation and their cells line up (tiles cut from one grid);
   *  false otherwise. */
  bool aligned_offset(const Raster& other, long& dcol, long& drow) const;

 private:
  std::string path_;
  std::size_t cols_ = 0, rows_ = 0;
  std::vector<double> heights_m_;
  double to_grid_[6] = {};    // inverse geotransform: CRS (x, y) -> pixel (col, row) edges
  double from_grid_[6] = {};  // geotransform
  struct Crs;                 // GDAL handles: the raster's CRS and WGS84 -> it (raster.cpp)
  std::unique_ptr<Crs> crs_;
};

}  // namespace optiline::terrain
