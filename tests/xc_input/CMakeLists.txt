optiline_test(xc_input_test LABELS unit
              SOURCES igc_parser_test.cpp flight_detect_test.cpp geo_export_test.cpp
                      igc_boundary_test.cpp detect_boundary_test.cpp out_of_order_test.cpp
                      DEPS optiline_xc optiline_export optiline_sim)
optiline_test(xc_input_peer_test LABELS regression SOURCES igc_peer_test.cpp DEPS optiline_xc)
optiline_test(xc_decimation_test LABELS regression SOURCES decimation_test.cpp DEPS optiline_xc)
optiline_test(xc_input_cli_test NEEDS_CLI LABELS unit SOURCES simulate_cli_test.cpp DEPS optiline_core)
optiline_test(xc_missing_date_test LABELS unit SOURCES missing_date_test.cpp
              DEPS optiline_xc optiline_export)
optiline_test(xc_altitude_outlier_test LABELS unit SOURCES altitude_outlier_test.cpp
              DEPS optiline_xc optiline_render)
