optiline_test(terrain_test LABELS unit SOURCES terrain_test.cpp DEPS optiline_terrain GeographicLib::GeographicLib GDAL::GDAL)
