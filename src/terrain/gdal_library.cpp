#include "terrain/gdal_library.hpp"

#include <dlfcn.h>

#include "core/shared_library.hpp"

namespace optiline::terrain {
namespace {

template <typename Fn>
void resolve(void* handle, Fn& fn, const char* name) {
  fn = reinterpret_cast<Fn>(core::shared_library_symbol(handle, OPTILINE_GDAL_SONAME, name));
}

GdalLibrary load() {
  // RTLD_GLOBAL: GDAL's drivers and PROJ resolve each other's symbols as when linked.
  void* h = core::open_shared_library({OPTILINE_GDAL_SONAME, "libgdal.so"}, RTLD_GLOBAL,
                                      "terrain rasters need GDAL: apt-get install libgdal32");
  GdalLibrary g{};
#define OPTILINE_GDAL_RESOLVE(field, symbol) resolve(h, g.field, #symbol)
  OPTILINE_GDAL_RESOLVE(all_register, GDALAllRegister);
  OPTILINE_GDAL_RESOLVE(open_ex, GDALOpenEx);
  OPTILINE_GDAL_RESOLVE(close, GDALClose);
  OPTILINE_GDAL_RESOLVE(raster_count, GDALGetRasterCount);
  OPTILINE_GDAL_RESOLVE(raster_x_size, GDALGetRasterXSize);
  OPTILINE_GDAL_RESOLVE(raster_y_size, GDALGetRasterYSize);
  OPTILINE_GDAL_RESOLVE(spatial_ref, GDALGetSpatialRef);
  OPTILINE_GDAL_RESOLVE(geo_transform, GDALGetGeoTransform);
  OPTILINE_GDAL_RESOLVE(inv_geo_transform, GDALInvGeoTransform);
  OPTILINE_GDAL_RESOLVE(raster_band, GDALGetRasterBand);
  OPTILINE_GDAL_RESOLVE(raster_io, GDALRasterIO);
  OPTILINE_GDAL_RESOLVE(nodata_value, GDALGetRasterNoDataValue);
  OPTILINE_GDAL_RESOLVE(data_type, GDALGetRasterDataType);
  OPTILINE_GDAL_RESOLVE(new_srs, OSRNewSpatialReference);
  OPTILINE_GDAL_RESOLVE(clone_srs, OSRClone);
  OPTILINE_GDAL_RESOLVE(destroy_srs, OSRDestroySpatialReference);
  OPTILINE_GDAL_RESOLVE(set_well_known_geog_cs, OSRSetWellKnownGeogCS);
  OPTILINE_GDAL_RESOLVE(set_axis_mapping_strategy, OSRSetAxisMappingStrategy);
  OPTILINE_GDAL_RESOLVE(is_same, OSRIsSame);
  OPTILINE_GDAL_RESOLVE(new_transformation, OCTNewCoordinateTransformation);
  OPTILINE_GDAL_RESOLVE(destroy_transformation, OCTDestroyCoordinateTransformation);
  OPTILINE_GDAL_RESOLVE(transform, OCTTransform);
  OPTILINE_GDAL_RESOLVE(push_error_handler, CPLPushErrorHandler);
  OPTILINE_GDAL_RESOLVE(pop_error_handler, CPLPopErrorHandler);
  OPTILINE_GDAL_RESOLVE(error_reset, CPLErrorReset);
  OPTILINE_GDAL_RESOLVE(last_error_msg, CPLGetLastErrorMsg);
#undef OPTILINE_GDAL_RESOLVE
  g.all_register();
  return g;
}

}  // namespace

const GdalLibrary& gdal() {
  // A failed load throws out of the initialiser, so the next call tries again.
  static const GdalLibrary library = load();
  return library;
}

}  // namespace optiline::terrain
