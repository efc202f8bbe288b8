#include "terrain/raster.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "terrain/gdal_library.hpp"

namespace optiline::terrain {

/** The raster's coordinate reference system and the transformation from WGS84 to it (null when
 *  the CRS is WGS84 itself), owned. */
struct Raster::Crs {
  OGRSpatialReferenceH srs = nullptr;
  OGRCoordinateTransformationH from_wgs84 = nullptr;
  Crs() = default;
  Crs(const Crs&) = delete;
  Crs& operator=(const Crs&) = delete;
  ~Crs() {
    if (from_wgs84 != nullptr) gdal().destroy_transformation(from_wgs84);
    if (srs != nullptr) gdal().destroy_srs(srs);
  }
};

namespace {

void ignore_gdal_message(CPLErr, CPLErrorNum, const char*) {}

// GDAL reports through a global handler that prints "ERROR n: ..." to stderr; while a raster is
// read its messages are kept quiet (GDAL still records the last one) and put into the
// InputError instead.
class QuietGdalErrors {
 public:
  QuietGdalErrors() {
    gdal().push_error_handler(ignore_gdal_message);
    gdal().error_reset();
  }
  ~QuietGdalErrors() { gdal().pop_error_handler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

std::string gdal_reason(const std::string& fallback) {
  const char* msg = gdal().last_error_msg();
  return (msg != nullptr && *msg != '\0') ? std::string(msg) : fallback;
}

/** An open dataset, closed at scope exit. */
class Dataset {
 public:
  explicit Dataset(const std::string& path)
      : ds_(gdal().open_ex(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr,
                           nullptr)) {
    if (ds_ == nullptr) {
      throw core::InputError(
          path, "not a raster GDAL can read (" + gdal_reason("GDAL gave no reason") + ")");
    }
  }
  ~Dataset() { gdal().close(ds_); }
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;
  GDALDatasetH get() const noexcept { return ds_; }

 private:
  GDALDatasetH ds_;
};

void check_shape(const Dataset& ds, const std::string& path) {
  if (gdal().raster_count(ds.get()) < 1) throw core::InputError(path, "the raster has no band");
  if (gdal().raster_x_size(ds.get()) < 2 || gdal().raster_y_size(ds.get()) < 2) {
    throw core::InputError(path, "bilinear heights need at least 2 x 2 cells");
  }
}

/** `srs` with its axes in GIS order (x = easting or longitude, y = northing or latitude). */
OGRSpatialReferenceH traditional_order(OGRSpatialReferenceH srs) {
  gdal().set_axis_mapping_strategy(srs, OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

class Wgs84 {
 public:
  Wgs84() : srs_(traditional_order(gdal().new_srs(nullptr))) {
    gdal().set_well_known_geog_cs(srs_, "WGS84");
  }
  ~Wgs84() { gdal().destroy_srs(srs_); }
  Wgs84(const Wgs84&) = delete;
  Wgs84& operator=(const Wgs84&) = delete;
  OGRSpatialReferenceH get() const noexcept { return srs_; }

 private:
  OGRSpatialReferenceH srs_;
};

// Band `band` as float64, the raster's no-data value and non-finite values turned into NaN.
std::vector<double> read_heights(GDALRasterBandH band, std::size_t cols, std::size_t rows,
                                 const std::string& path) {
  std::vector<double> heights(cols * rows);
  if (gdal().raster_io(band, GF_Read, 0, 0, static_cast<int>(cols), static_cast<int>(rows),
                       heights.data(), static_cast<int>(cols), static_cast<int>(rows), GDT_Float64,
                       0, 0) != CE_None) {
    throw core::InputError(path, "cannot read the band (" + gdal_reason("read failed") + ")");
  }
  int has_nodata = 0;
  const double nodata = gdal().nodata_value(band, &has_nodata);
  // A Float32 band's no-data value is written as a double: compare it at the band's precision.
  const bool float32 = gdal().data_type(band) == GDT_Float32;
  for (double& h : heights) {
    const bool is_nodata =
        has_nodata != 0 &&
        (h == nodata || (float32 && static_cast<float>(h) == static_cast<float>(nodata)));
    if (is_nodata || !std::isfinite(h)) h = std::numeric_limits<double>::quiet_NaN();
  }
  return heights;
}

bool near_integer(double v, long& rounded) {
  rounded = std::lround(v);
  return std::abs(v - static_cast<double>(rounded)) < 1e-6;
}

}  // namespace

Raster::Raster(std::string path, int band) : path_(std::move(path)), crs_(std::make_unique<Crs>()) {
  const QuietGdalErrors quiet;
  const Dataset ds(path_);
  check_shape(ds, path_);
  const OGRSpatialReferenceH srs = gdal().spatial_ref(ds.get());
  if (srs == nullptr) {
    throw core::InputError(path_,
                           "the raster has no coordinate reference system (set one with "
                           "gdal_translate -a_srs EPSG:<code>)");
  }
  crs_->srs = traditional_order(gdal().clone_srs(srs));
  if (gdal().geo_transform(ds.get(), from_grid_) != CE_None) {
    throw core::InputError(path_, "the raster has no geotransform (cell positions unknown)");
  }
  if (gdal().inv_geo_transform(from_grid_, to_grid_) == 0) {
    throw core::InputError(path_, "the raster's geotransform is degenerate (zero cell size)");
  }
  const Wgs84 geographic;
  if (gdal().is_same(crs_->srs, geographic.get()) == 0) {
    crs_->from_wgs84 = gdal().new_transformation(geographic.get(), crs_->srs);
    if (crs_->from_wgs84 == nullptr) {
      throw core::InputError(path_,
                             "GDAL cannot transform WGS84 to the raster's coordinate "
                             "reference system (" +
                                 gdal_reason("no transformation") + ")");
    }
  }
  cols_ = static_cast<std::size_t>(gdal().raster_x_size(ds.get()));
  rows_ = static_cast<std::size_t>(gdal().raster_y_size(ds.get()));
  const int bands = gdal().raster_count(ds.get());
  if (band < 1 || band > bands) {
    throw core::InputError(path_, "the raster has " + std::to_string(bands) + " band(s), no band " +
                                      std::to_string(band));
  }
  heights_m_ = read_heights(gdal().raster_band(ds.get(), band), cols_, rows_, path_);
}

Raster::~Raster() = default;
Raster::Raster(Raster&&) noexcept = default;
Raster& Raster::operator=(Raster&&) noexcept = default;

bool Raster::locate(double lat_deg, double lon_deg, GridPoint& at) const {
  double x = lon_deg, y = lat_deg;
  if (crs_->from_wgs84 != nullptr && gdal().transform(crs_->from_wgs84, 1, &x, &y, nullptr) == 0) {
    return false;
  }
  // The geotransform maps pixel edges; cell centres sit half a cell in.
  at.col = to_grid_[0] + to_grid_[1] * x + to_grid_[2] * y - 0.5;
  at.row = to_grid_[3] + to_grid_[4] * x + to_grid_[5] * y - 0.5;
  return std::isfinite(at.col) && std::isfinite(at.row);
}

bool Raster::covers(const GridPoint& at) const noexcept {
  return at.col >= -0.5 && at.col <= static_cast<double>(cols_) - 0.5 && at.row >= -0.5 &&
         at.row <= static_cast<double>(rows_) - 0.5;
}

bool Raster::aligned_offset(const Raster& other, long& dcol, long& drow) const {
  for (int k : {1, 2, 4, 5}) {
    const double scale = std::abs(from_grid_[1]) + std::abs(from_grid_[5]);
    if (std::abs(from_grid_[k] - other.from_grid_[k]) > 1e-9 * scale) return false;
  }
  if (gdal().is_same(crs_->srs, other.crs_->srs) == 0) return false;
  // Our cell (0, 0)'s centre, in the other grid.
  const double x = from_grid_[0] + 0.5 * from_grid_[1] + 0.5 * from_grid_[2];
  const double y = from_grid_[3] + 0.5 * from_grid_[4] + 0.5 * from_grid_[5];
  const double col = other.to_grid_[0] + other.to_grid_[1] * x + other.to_grid_[2] * y - 0.5;
  const double row = other.to_grid_[3] + other.to_grid_[4] * x + other.to_grid_[5] * y - 0.5;
  return near_integer(col, dcol) && near_integer(row, drow);
}

}  // namespace optiline::terrain
