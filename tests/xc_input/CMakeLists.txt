optiline_test(xc_input_peer_test LABELS regression SOURCES igc_peer_test.cpp DEPS optiline_xc)
