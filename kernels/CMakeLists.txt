# OpenCL C kernels, embedded into the executable (see cmake/embed.cmake).
file(GLOB kernel_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cl")
if(kernel_files)
  optiline_embed(optiline_kernels NAME kernels FILES ${kernel_files})
endif()
