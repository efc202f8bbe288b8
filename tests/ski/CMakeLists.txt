# (turn_carve_test.cpp's kInf and oracle_time clash with turn_radius_test.cpp's in one unity batch)
set_source_files_properties(turn_carve_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
optiline_test(ski_unit_test LABELS unit
  SOURCES segment_test.cpp course_test.cpp mesh_test.cpp dp_test.cpp brute_force_test.cpp
          optimizer_test.cpp refine_test.cpp polish_test.cpp carving_test.cpp turn_radius_test.cpp
          turn_carve_test.cpp ski_test_support.cpp
  DEPS optiline_ski optiline_examples)
optiline_test(ski_slow_test LABELS slow
  SOURCES slow_test.cpp ski_test_support.cpp
  DEPS optiline_ski optiline_examples)
optiline_test(ski_cli_test NEEDS_CLI LABELS regression
  SOURCES cli_test.cpp ski_test_support.cpp
  DEPS optiline_ski optiline_examples)
optiline_test(ski_terrain_test LABELS unit
  SOURCES terrain_course_test.cpp ski_test_support.cpp
  DEPS optiline_ski optiline_coach optiline_examples GeographicLib::GeographicLib GDAL::GDAL)
optiline_test(ski_terrain_grid_test LABELS unit
  SOURCES terrain_grid_test.cpp ski_test_support.cpp
  DEPS optiline_ski optiline_examples GeographicLib::GeographicLib GDAL::GDAL)
