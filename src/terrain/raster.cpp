#include "terrain/raster.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <limits>
#include <mutex>

#include "core/errors.hpp"

namespace optiline::terrain {
namespace {

// GDAL reports through a global handler that prints "ERROR n: ..." to stderr; while a raster is
// read its messages are kept quiet and put into the InputError instead.
class QuietGdalErrors {
 public:
  QuietGdalErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

std::string gdal_reason(const std::string& fallback) {
  const char* msg = CPLGetLastErrorMsg();
  return (msg != nullptr && *msg != '\0') ? std::string(msg) : fallback;
}

GDALDatasetUniquePtr open_dataset(const std::string& path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) {
    throw core::InputError(
        path, "not a raster GDAL can read (" + gdal_reason("GDAL gave no reason") + ")");
  }
  if (ds->GetRasterCount() < 1) throw core::InputError(path, "the raster has no band");
  if (ds->GetRasterXSize() < 2 || ds->GetRasterYSize() < 2) {
    throw core::InputError(path, "bilinear heights need at least 2 x 2 cells");
  }
  return ds;
}

std::unique_ptr<OGRSpatialReference> read_crs(GDALDataset& ds, const std::string& path) {
  const OGRSpatialReference* crs = ds.GetSpatialRef();
  if (crs == nullptr || crs->IsEmpty()) {
    throw core::InputError(path,
                           "the raster has no coordinate reference system (set one with "
                           "gdal_translate -a_srs EPSG:<code>)");
  }
  auto copy = std::make_unique<OGRSpatialReference>(*crs);
  copy->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting or longitude
  return copy;
}

OGRSpatialReference wgs84() {
  OGRSpatialReference srs;
  srs.SetWellKnownGeogCS("WGS84");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = longitude, y = latitude
  return srs;
}

// Band 1 as float64, the raster's no-data value and non-finite values turned into NaN.
std::vector<double> read_heights(GDALRasterBand& band, std::size_t cols, std::size_t rows,
                                 const std::string& path) {
  std::vector<double> heights(cols * rows);
  if (band.RasterIO(GF_Read, 0, 0, static_cast<int>(cols), static_cast<int>(rows), heights.data(),
                    static_cast<int>(cols), static_cast<int>(rows), GDT_Float64, 0, 0,
                    nullptr) != CE_None) {
    throw core::InputError(path, "cannot read band 1 (" + gdal_reason("read failed") + ")");
  }
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  // A Float32 band's no-data value is written as a double: compare it at the band's precision.
  const bool float32 = band.GetRasterDataType() == GDT_Float32;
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

Raster::Raster(std::string path, int band) : path_(std::move(path)) {
  const QuietGdalErrors quiet;
  GDALDatasetUniquePtr ds = open_dataset(path_);
  crs_ = read_crs(*ds, path_);
  if (ds->GetGeoTransform(from_grid_) != CE_None) {
    throw core::InputError(path_, "the raster has no geotransform (cell positions unknown)");
  }
  if (GDALInvGeoTransform(from_grid_, to_grid_) == 0) {
    throw core::InputError(path_, "the raster's geotransform is degenerate (zero cell size)");
  }
  const OGRSpatialReference geographic = wgs84();
  if (!crs_->IsSame(&geographic)) {
    from_wgs84_.reset(OGRCreateCoordinateTransformation(&geographic, crs_.get()));
    if (!from_wgs84_) {
      throw core::InputError(path_,
                             "GDAL cannot transform WGS84 to the raster's coordinate "
                             "reference system (" +
                                 gdal_reason("no transformation") + ")");
    }
  }
  cols_ = static_cast<std::size_t>(ds->GetRasterXSize());
  rows_ = static_cast<std::size_t>(ds->GetRasterYSize());
  if (band < 1 || band > ds->GetRasterCount()) {
    throw core::InputError(path_, "the raster has " + std::to_string(ds->GetRasterCount()) +
                                      " band(s), no band " + std::to_string(band));
  }
  heights_m_ = read_heights(*ds->GetRasterBand(band), cols_, rows_, path_);
}

Raster::~Raster() = default;
Raster::Raster(Raster&&) noexcept = default;
Raster& Raster::operator=(Raster&&) noexcept = default;

bool Raster::locate(double lat_deg, double lon_deg, GridPoint& at) const {
  double x = lon_deg, y = lat_deg;
  if (from_wgs84_ && from_wgs84_->Transform(1, &x, &y) == 0) return false;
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
  if (!crs_->IsSame(other.crs_.get())) return false;
  // Our cell (0, 0)'s centre, in the other grid.
  const double x = from_grid_[0] + 0.5 * from_grid_[1] + 0.5 * from_grid_[2];
  const double y = from_grid_[3] + 0.5 * from_grid_[4] + 0.5 * from_grid_[5];
  const double col = other.to_grid_[0] + other.to_grid_[1] * x + other.to_grid_[2] * y - 0.5;
  const double row = other.to_grid_[3] + other.to_grid_[4] * x + other.to_grid_[5] * y - 0.5;
  return near_integer(col, dcol) && near_integer(row, drow);
}

}  // namespace optiline::terrain
