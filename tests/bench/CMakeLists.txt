# Each tests/bench/<name>_bench.cpp is a benchmark program bench_<name> that prints figures.
# Built with the project (so they never rot) but never run as tests.
file(GLOB bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src IN LISTS bench_srcs)
  get_filename_component(stem "${src}" NAME_WE)
  string(REGEX REPLACE "_bench$" "" name "${stem}")
  add_executable(bench_${name} "${src}")
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
  target_include_directories(bench_${name} PRIVATE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(bench_${name} PRIVATE OPTILINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_${name} PRIVATE optiline_warnings optiline_core optiline_model
    optiline_geo optiline_terrain optiline_cl optiline_ski optiline_xc optiline_examples)
  # the terrain benchmarks write their rasters with GDAL's API (optiline itself dlopens it)
  if(name MATCHES "terrain")
    target_link_libraries(bench_${name} PRIVATE GDAL::GDAL)
  endif()
endforeach()
