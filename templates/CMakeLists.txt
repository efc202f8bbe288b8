# Report templates, embedded into the executable (see cmake/embed.cmake).
file(GLOB template_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.mustache"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.css")
if(template_files)
  optiline_embed(optiline_templates NAME templates FILES ${template_files})
endif()
