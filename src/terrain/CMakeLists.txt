# libgdal is not linked: gdal_library.cpp opens it on the first raster read (start-up cost, see
# gdal_library.hpp). Its headers are used as usual.
optiline_module(terrain DEPS optiline_core SYSTEM_DEPS ${CMAKE_DL_LIBS})
target_include_directories(optiline_terrain SYSTEM PRIVATE
                           $<TARGET_PROPERTY:GDAL::GDAL,INTERFACE_INCLUDE_DIRECTORIES>)
optiline_soname(_gdal_soname gdal "")
target_compile_definitions(optiline_terrain PRIVATE OPTILINE_GDAL_SONAME="${_gdal_soname}")
