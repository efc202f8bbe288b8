#pragma once
/** Test support: writes small north-up rasters with GDAL's API (any driver GDAL can create a
 *  copy with: GTiff, AAIGrid, ...), heights from a function of the cell centre's CRS coordinates.
 *  Shared by tests/terrain and tests/bench/terrain_bench.cpp. */
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace optiline::terrain::testing {

/** A north-up grid: top-left corner, cell size, size, CRS. */
struct GridSpec {
  double west = 0;               ///< x of the left edge, CRS units
  double north = 0;              ///< y of the top edge, CRS units
  double cell_x = 1;             ///< cell width, CRS units
  double cell_y = 1;             ///< cell height, CRS units (rows go south)
  int cols = 2;                  ///< columns
  int rows = 2;                  ///< rows
  int epsg = 4326;               ///< CRS as an EPSG code; 0 writes no CRS
  std::optional<double> nodata;  ///< the band's no-data value
  /** x of column c's centre. */
  double centre_x(int c) const { return west + (c + 0.5) * cell_x; }
  /** y of row r's centre. */
  double centre_y(int r) const { return north - (r + 0.5) * cell_y; }
};

/** Writes `spec` to `path` with `driver`, cell (c, r) = height(centre x, centre y), and the
 *  cells listed in `nodata_cells` (column, row) set to spec.nodata. */
inline void write_raster(const std::string& path, const char* driver, const GridSpec& spec,
                         const std::function<double(double, double)>& height,
                         const std::vector<std::pair<int, int>>& nodata_cells = {}) {
  GDALAllRegister();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* out = GetGDALDriverManager()->GetDriverByName(driver);
  if (mem == nullptr || out == nullptr)
    throw std::runtime_error("no GDAL driver " + std::string(driver));
  GDALDatasetUniquePtr ds(mem->Create("", spec.cols, spec.rows, 1, GDT_Float64, nullptr));
  double gt[6] = {spec.west, spec.cell_x, 0, spec.north, 0, -spec.cell_y};
  ds->SetGeoTransform(gt);
  if (spec.epsg != 0) {
    OGRSpatialReference srs;
    srs.importFromEPSG(spec.epsg);
    ds->SetSpatialRef(&srs);
  }
  std::vector<double> z(static_cast<std::size_t>(spec.cols) * spec.rows);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c)
      z[r * spec.cols + c] = height(spec.centre_x(c), spec.centre_y(r));
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (spec.nodata) {
    band->SetNoDataValue(*spec.nodata);
    for (auto [c, r] : nodata_cells) z[r * spec.cols + c] = *spec.nodata;
  }
  if (band->RasterIO(GF_Write, 0, 0, spec.cols, spec.rows, z.data(), spec.cols, spec.rows,
                     GDT_Float64, 0, 0, nullptr) != CE_None) {
    throw std::runtime_error("cannot fill the raster for " + path);
  }
  GDALDatasetUniquePtr copy(
      out->CreateCopy(path.c_str(), ds.get(), FALSE, nullptr, nullptr, nullptr));
  if (!copy) throw std::runtime_error("cannot write " + path);
}

}  // namespace optiline::terrain::testing
