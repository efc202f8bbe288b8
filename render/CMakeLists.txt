# 2-D plates (Cairo) and 3-D plates (OSMesa). Reads only src/model structs: render/ never
# includes xc/, ski/, cl/ or geo/ headers (tests/render/layering_test.cpp checks it).
optiline_embed(optiline_render_fonts NAME fonts FILES "${CMAKE_CURRENT_SOURCE_DIR}/fonts/DejaVuSans.ttf")

file(GLOB render_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/cairo/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp")
add_library(optiline_render STATIC ${render_srcs})
target_include_directories(optiline_render PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}")
target_link_libraries(optiline_render
  PUBLIC optiline_core optiline_model
  PRIVATE optiline_warnings optiline_render_fonts)
# Cairo (and FreeType), libOSMesa and librsvg are not linked: cairo/cairo_library.cpp opens Cairo
# on the first plate or PNG, gl/osmesa_loader.cpp libOSMesa on the first 3-D plate, image_diff.cpp
# librsvg on the first SVG it rasterises (start-up cost). Their headers are used as usual (Cairo's
# are public: the render API names cairo types); each soname (lib*.so.MAJOR) comes from its
# development symlink.
target_include_directories(optiline_render SYSTEM PUBLIC ${CAIRO_INCLUDE_DIRS})
target_include_directories(optiline_render SYSTEM PRIVATE ${FREETYPE_INCLUDE_DIRS}
                                                          ${OSMESA_INCLUDE_DIRS} ${RSVG_INCLUDE_DIRS})
optiline_soname(_cairo_soname cairo "${CAIRO_LIBRARY_DIRS}")
optiline_soname(_osmesa_soname OSMesa "${OSMESA_LIBRARY_DIRS}")
optiline_soname(_rsvg_soname rsvg-2 "${RSVG_LIBRARY_DIRS}")
target_compile_definitions(optiline_render PRIVATE OPTILINE_CAIRO_SONAME="${_cairo_soname}"
                                                   OPTILINE_OSMESA_SONAME="${_osmesa_soname}"
                                                   OPTILINE_RSVG_SONAME="${_rsvg_soname}")
