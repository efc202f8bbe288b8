# Tests: GoogleTest executables registered with ctest, labelled unit | regression | golden |
# opencl | browser | slow (README.md, Layout). ../shared is found at OPTILINE_SHARED_DIR; tests
# that need it skip when it is absent.
include(GoogleTest)
get_filename_component(_shared "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(OPTILINE_SHARED_DIR "${_shared}" CACHE PATH "shared/ folder with peers (optional)")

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
  # Test code itself at -O1: the engines it calls are the libraries' -O3 build, and the test
  # files, heavy with GoogleTest and JSON templates, compile about a fifth faster.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_link_libraries(${name} PRIVATE optiline_warnings GTest::gtest GTest::gtest_main ${T_DEPS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE ${T_DEFINES}
    OPTILINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OPTILINE_SHARED_DIR="${OPTILINE_SHARED_DIR}"
    OPTILINE_BINARY="$<TARGET_FILE:optiline>"
    OPTILINE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/${name}-out")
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
