cmake_minimum_required(VERSION 3.25)
project(optiline VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Unity builds (batches of 8 files per translation unit) for every target: each file of a
# module includes the same heavy headers (nlohmann's JSON, Cairo, GoogleTest), compiled once per
# batch instead of once per file (figures: README, Quick start). Files of one target therefore share their anonymous namespaces: a name defined in two of
# them is a compile error (never a silent pick); a target or file that must stay alone says so
# (src/ski, tests/ski). -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

option(OPTILINE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OPTILINE_TESTS "Build the test suite" ON)
option(OPTILINE_FUZZ "Build the libFuzzer programs (clang only; implies sanitizers)" OFF)
option(OPTILINE_WERROR "Treat warnings as errors on our targets" ON)

# Warnings as errors on our own targets only; third-party headers are SYSTEM.
add_library(optiline_warnings INTERFACE)
target_compile_options(optiline_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough
  $<$<BOOL:${OPTILINE_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict on std::string concatenation at -O2+ (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(OPTILINE_FUZZ)
  # Every library gets coverage instrumentation; only the fuzz programs link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(OPTILINE_SANITIZE ON)
endif()
if(OPTILINE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR NAMES GeographicLib/Geodesic.hpp REQUIRED)
add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
set_target_properties(GeographicLib::GeographicLib PROPERTIES
  IMPORTED_LOCATION "${GEOGRAPHICLIB_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${GEOGRAPHICLIB_INCLUDE_DIR}")
find_package(OpenCL REQUIRED)
find_package(GDAL CONFIG REQUIRED)  # elevation rasters (src/terrain)
find_package(NLopt REQUIRED)  # the ski line's continuous polish (SLSQP)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-png cairo-svg cairo-ft)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)  # SVG plates in `optiline diff`
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)  # athletes' GPX runs
find_path(MUSTACHE_INCLUDE_DIR NAMES kainjow/mustache.hpp REQUIRED)
add_library(kainjow::mustache INTERFACE IMPORTED)
set_target_properties(kainjow::mustache PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${MUSTACHE_INCLUDE_DIR}")
find_package(GTest)

include(cmake/embed.cmake)

add_subdirectory(src)
add_subdirectory(kernels)
add_subdirectory(render)
add_subdirectory(templates)
add_subdirectory(examples)
add_subdirectory(src/cli)

if(OPTILINE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks: programs that print figures (tests/bench/*_bench.cpp), never timed tests. The
# sanitizer pass does not build them: their figures are the release build's, and no test runs them.
if(NOT OPTILINE_SANITIZE)
  add_subdirectory(tests/bench)
endif()
