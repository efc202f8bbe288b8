# Tests: GoogleTest executables registered with ctest, labelled unit | regression | golden |
# opencl | browser | slow (README.md, Layout). ../shared is found at OPTILINE_SHARED_DIR; tests
# that need it skip when it is absent.
include(GoogleTest)
get_filename_component(_shared "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(OPTILINE_SHARED_DIR "${_shared}" CACHE PATH "shared/ folder with peers (optional)")

# What every test program compiles with. The definitions are the same for all (OPTILINE_TEST_OUT
# is found at run time, test_out.hpp), so that one precompiled header serves them all: clang
# refuses a precompiled header built with another value of a macro the command line defines.
add_library(optiline_test_out STATIC test_out.cpp)
function(_optiline_test_settings target)
  # Test code itself at -O1: the engines it calls are the libraries' -O3 build, and the test
  # files, heavy with GoogleTest and JSON templates, compile about a fifth faster.
  # GCC 12 at -O1 reports std::string's operator+ on a literal as out of bounds or overflowing
  # (GCC bug 105651, false positives); -Winvalid-pch makes a precompiled header that cannot be
  # used an error. -Wno-subobject-linkage: in a unity batch a test file is no longer the main
  # file, so g++ flags each TEST_F class whose fixture lives in that file's anonymous namespace.
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>
                         $<$<CXX_COMPILER_ID:GNU>:-Winvalid-pch -Wno-array-bounds
                         -Wno-stringop-overflow -Wno-subobject-linkage>)
  target_link_libraries(${target} PRIVATE optiline_warnings GTest::gtest)
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}"
                             "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${target} PRIVATE
    OPTILINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OPTILINE_SHARED_DIR="${OPTILINE_SHARED_DIR}"
    OPTILINE_BINARY="$<TARGET_FILE:optiline>"
    OPTILINE_TEST_OUT=optiline::test::test_out_dir\(\))
endfunction()
# The program that owns the shared precompiled header (test_pch.hpp): GoogleTest and JSON parsed
# once a build instead of about 3 s of compile in each of some 90 test files.
add_executable(optiline_test_pch_host test_pch_host.cpp)
_optiline_test_settings(optiline_test_pch_host)
target_precompile_headers(optiline_test_pch_host PRIVATE test_pch.hpp)

# optiline_test(<name> [NEEDS_CLI] [TIMEOUT s] LABELS <labels...> SOURCES <files...> DEPS <libs...>
#               [DEFINES <definitions...>])
function(optiline_test name)
  cmake_parse_arguments(T "NEEDS_CLI" "TIMEOUT" "LABELS;SOURCES;DEPS;DEFINES" ${ARGN})
  # The sanitizer pass leaves out the browser tests (Chromium is not instrumented; the pages they
  # load come from the report code every other report test runs) and the slow studies (an oracle
  # or mesh study at several times the release cost): the release pass runs them.
  if(OPTILINE_SANITIZE AND ("browser" IN_LIST T_LABELS OR "slow" IN_LIST T_LABELS))
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  _optiline_test_settings(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest_main optiline_test_out ${T_DEPS})
  # Extra definitions are macros the shared header does not use, so it still applies.
  target_compile_definitions(${name} PRIVATE ${T_DEFINES})
  target_precompile_headers(${name} REUSE_FROM optiline_test_pch_host)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  # One process per test case, but never two of one executable at once: the tests of a file
  # share its output folder (OPTILINE_TEST_OUT) and may use the same file names in it.
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       RESOURCE_LOCK ${name} DISCOVERY_TIMEOUT 60)
  if(T_NEEDS_CLI)  # tests that run build/optiline
    add_dependencies(${name} optiline)
  endif()
endfunction()

# tests/bench holds benchmark programs, added from the top level.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(d IN LISTS test_dirs)
  if(IS_DIRECTORY "${d}" AND EXISTS "${d}/CMakeLists.txt" AND NOT d MATCHES "/bench$")
    add_subdirectory("${d}")
  endif()
endforeach()
