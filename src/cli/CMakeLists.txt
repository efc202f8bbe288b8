# The executable: every src/cli/*.cpp is a subcommand that registers itself (command.hpp).
file(GLOB cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(optiline ${cli_srcs})
set_target_properties(optiline PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
target_link_libraries(optiline PRIVATE optiline_warnings CLI11::CLI11
  optiline_core optiline_model optiline_geo optiline_cl optiline_ski optiline_sim optiline_xc optiline_report optiline_batch
  optiline_render optiline_templates optiline_kernels optiline_rules optiline_examples)
