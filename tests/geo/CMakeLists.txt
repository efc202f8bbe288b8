optiline_test(geo_test LABELS unit SOURCES earth_test.cpp projection_test.cpp DEPS optiline_geo)
