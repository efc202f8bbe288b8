# XC scorer tests: rule files, the solver against an exhaustive oracle, the peer's flights, the CLI.
# (One label for the slow ones: optiline_test passes LABELS through gtest_discover_tests, which
# splits a list of labels into separate properties.)
# The independent re-scorer (rule text, own distances and rounding; no src/xc scoring code).
add_library(xc_indep STATIC independent_scorer.cpp)
target_link_libraries(xc_indep PRIVATE optiline_warnings PUBLIC optiline_model GeographicLib::GeographicLib)
target_include_directories(xc_indep PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(xc_indep PRIVATE OPTILINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
optiline_test(xc_rules_test LABELS unit SOURCES rules_test.cpp DEPS optiline_xc)
optiline_test(xc_score_option_test LABELS unit SOURCES score_option_test.cpp DEPS optiline_xc)
optiline_test(xc_solver_test LABELS unit SOURCES solver_test.cpp oracle.cpp
              DEPS optiline_xc xc_indep)
optiline_test(xc_solver_slow_test LABELS slow SOURCES solver_test.cpp oracle.cpp
              DEPS optiline_xc xc_indep DEFINES OPTILINE_XC_SLOW=1)
optiline_test(xc_peer_test LABELS regression SOURCES peer_test.cpp DEPS optiline_xc xc_indep)
optiline_test(xc_peer_slow_test LABELS slow SOURCES peer_test.cpp
              DEPS optiline_xc xc_indep DEFINES OPTILINE_PEER_SLOW=1)
optiline_test(xc_cli_test NEEDS_CLI LABELS unit SOURCES cli_test.cpp
              DEPS optiline_xc xc_indep)
optiline_test(xc_claim_test LABELS unit SOURCES claim_test.cpp claim_steps_test.cpp DEPS optiline_xc)
optiline_test(xc_traits_test LABELS unit SOURCES traits_test.cpp DEPS optiline_xc)
optiline_test(xc_independent_test LABELS unit SOURCES independent_test.cpp oracle.cpp
              DEPS optiline_xc xc_indep)
optiline_test(xc_node_bounds_test LABELS unit SOURCES node_bounds_test.cpp oracle.cpp
              DEPS optiline_xc)
optiline_test(xc_rule_boundary_test LABELS unit SOURCES rule_boundary_test.cpp DEPS optiline_xc
              xc_indep)
optiline_test(xc_report_paths_test NEEDS_CLI LABELS unit SOURCES report_paths_test.cpp
              DEPS optiline_render optiline_report PkgConfig::PUGIXML)
# The ground under a flight: synthetic rasters written with GDAL's API (tests/terrain), closed-form
# heights above ground, an AGL airspace over rising ground.
optiline_test(xc_terrain_test LABELS unit SOURCES terrain_test.cpp
              DEPS optiline_xc GeographicLib::GeographicLib GDAL::GDAL)
optiline_test(xc_terrain_cli_test NEEDS_CLI LABELS unit SOURCES terrain_cli_test.cpp
              DEPS optiline_terrain nlohmann_json::nlohmann_json GDAL::GDAL)
# The per-fix furthest chords from the hull against brute force and the tree search.
optiline_test(xc_furthest_test LABELS unit SOURCES furthest_test.cpp oracle.cpp DEPS optiline_xc)
