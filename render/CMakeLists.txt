# 2-D plates (Cairo) and 3-D plates (OSMesa). Reads only src/model structs: render/ never
# includes xc/, ski/, cl/ or geo/ headers (tests/render/layering_test.cpp checks it).
optiline_embed(optiline_render_fonts NAME fonts FILES "${CMAKE_CURRENT_SOURCE_DIR}/fonts/DejaVuSans.ttf")

file(GLOB render_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/cairo/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp")
add_library(optiline_render STATIC ${render_srcs})
target_include_directories(optiline_render PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}")
target_link_libraries(optiline_render
  PUBLIC optiline_core optiline_model PkgConfig::CAIRO
  PRIVATE optiline_warnings optiline_render_fonts PkgConfig::FREETYPE ${CMAKE_DL_LIBS}
          PkgConfig::RSVG)
# libOSMesa is not linked: gl/osmesa_loader.cpp opens it on the first 3-D plate (start-up cost).
# Its headers are used as usual; the soname comes from the development symlink.
target_include_directories(optiline_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
find_library(OPTILINE_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(READ_SYMLINK "${OPTILINE_OSMESA_LIBRARY}" _osmesa_soname)
get_filename_component(_osmesa_soname "${_osmesa_soname}" NAME)
target_compile_definitions(optiline_render PRIVATE OPTILINE_OSMESA_SONAME="${_osmesa_soname}")
