# The executable: every src/cli/*.cpp is a subcommand that registers itself (command.hpp).
file(GLOB cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(optiline ${cli_srcs})
# Unity build: every subcommand file includes CLI11, which is header-only in Debian 12 and took
# about 11 s of CPU per file to compile again; two unity files compile it twice, not 15 times.
# The files' anonymous namespaces therefore share a scope: helper names must be unique across
# src/cli (the build fails on a clash, it cannot pick the wrong one).
set_target_properties(optiline PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}"
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_link_libraries(optiline PRIVATE optiline_warnings CLI11::CLI11
  optiline_core optiline_model optiline_geo optiline_cl optiline_ski optiline_coach optiline_sim optiline_xc optiline_export optiline_report optiline_batch
  optiline_render optiline_templates optiline_kernels optiline_rules optiline_examples)
