#pragma once
/** GDAL's C API, opened with dlopen on the first raster read (src/terrain/README.md, "Loading
 *  GDAL"). Linking libgdal loads about 110 shared libraries (HDF5, NetCDF, poppler, PROJ, ...)
 *  whose loading and static initialisers cost ~50 ms of every start-up, so a flight scored
 *  without `--terrain` or a plane ski course never loads it. The GDAL headers give the types;
 *  each entry point used is resolved by name once and called through this table. */
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

namespace optiline::terrain {

/** The GDAL C functions the raster reader calls, resolved from the library's own exports. */
struct GdalLibrary {
  decltype(&::GDALAllRegister) all_register;
  decltype(&::GDALOpenEx) open_ex;
  decltype(&::GDALClose) close;
  decltype(&::GDALGetRasterCount) raster_count;
  decltype(&::GDALGetRasterXSize) raster_x_size;
  decltype(&::GDALGetRasterYSize) raster_y_size;
  decltype(&::GDALGetSpatialRef) spatial_ref;
  decltype(&::GDALGetGeoTransform) geo_transform;
  decltype(&::GDALInvGeoTransform) inv_geo_transform;
  decltype(&::GDALGetRasterBand) raster_band;
  decltype(&::GDALRasterIO) raster_io;
  decltype(&::GDALGetRasterNoDataValue) nodata_value;
  decltype(&::GDALGetRasterDataType) data_type;
  decltype(&::OSRNewSpatialReference) new_srs;
  decltype(&::OSRClone) clone_srs;
  decltype(&::OSRDestroySpatialReference) destroy_srs;
  decltype(&::OSRSetWellKnownGeogCS) set_well_known_geog_cs;
  decltype(&::OSRSetAxisMappingStrategy) set_axis_mapping_strategy;
  decltype(&::OSRIsSame) is_same;
  decltype(&::OCTNewCoordinateTransformation) new_transformation;
  decltype(&::OCTDestroyCoordinateTransformation) destroy_transformation;
  decltype(&::OCTTransform) transform;
  decltype(&::CPLPushErrorHandler) push_error_handler;
  decltype(&::CPLPopErrorHandler) pop_error_handler;
  decltype(&::CPLErrorReset) error_reset;
  decltype(&::CPLGetLastErrorMsg) last_error_msg;
};

/** The library, opened and registered (GDALAllRegister) once, thread-safe. Throws
 *  core::DeviceError naming the library when it cannot be opened or lacks a function. */
const GdalLibrary& gdal();

}  // namespace optiline::terrain
