# Example courses (*.json), flights (*.igc) and athletes' runs (*.gpx, *.csv), embedded so `optiline demo` needs no files.
file(GLOB example_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.json"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.igc" "${CMAKE_CURRENT_SOURCE_DIR}/*.gpx"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.csv")
if(example_files)
  optiline_embed(optiline_examples NAME examples FILES ${example_files})
else()
  add_library(optiline_examples INTERFACE)
endif()
