optiline_test(geo_test LABELS unit SOURCES earth_test.cpp bounding_box_test.cpp DEPS optiline_geo)
