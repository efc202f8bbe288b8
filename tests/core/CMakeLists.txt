optiline_test(core_test LABELS unit SOURCES atomic_file_test.cpp embedded_test.cpp DEPS optiline_core)
