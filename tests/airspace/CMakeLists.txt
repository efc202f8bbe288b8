# Airspace tests: the OpenAir reader and the check against a hand-written corpus (data/), with an
# independent oracle (spherical winding number, geodesic circles) that does not call src/xc.
optiline_test(airspace_test LABELS unit SOURCES airspace_test.cpp
              DEPS optiline_xc GeographicLib::GeographicLib)
optiline_test(airspace_cli_test NEEDS_CLI LABELS unit SOURCES airspace_cli_test.cpp
              DEPS optiline_core GeographicLib::GeographicLib nlohmann_json::nlohmann_json)
