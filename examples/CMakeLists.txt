# Example courses (*.json) and flights (*.igc), embedded so `optiline demo` needs no files.
file(GLOB example_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.json"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.igc")
if(example_files)
  optiline_embed(optiline_examples NAME examples FILES ${example_files})
else()
  add_library(optiline_examples INTERFACE)
endif()
