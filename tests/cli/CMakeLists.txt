optiline_test(cli_atomic_test NEEDS_CLI LABELS regression SOURCES atomic_kill_test.cpp)
optiline_test(cli_hostile_test NEEDS_CLI LABELS regression SOURCES hostile_test.cpp)
optiline_test(cli_exit_codes_test NEEDS_CLI LABELS unit SOURCES exit_codes_test.cpp)
optiline_test(cli_diff_test NEEDS_CLI LABELS regression SOURCES diff_command_test.cpp
              DEPS optiline_render optiline_core)
optiline_test(cli_option_order_test NEEDS_CLI LABELS regression SOURCES option_order_test.cpp)
