# One library per module (OSRM style). Dependency direction:
#   cli -> report, render, xc, ski -> geo, cl, model -> core
# Each module globs its own sources so modules can grow without touching this file.
function(optiline_module name)
  cmake_parse_arguments(M "" "" "DEPS;SYSTEM_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  if(srcs)
    add_library(optiline_${name} STATIC ${srcs})
    target_include_directories(optiline_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}")
    target_link_libraries(optiline_${name} PUBLIC ${M_DEPS} ${M_SYSTEM_DEPS} PRIVATE optiline_warnings)
  else()  # a module with headers only (so far)
    add_library(optiline_${name} INTERFACE)
    target_include_directories(optiline_${name} INTERFACE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}")
    target_link_libraries(optiline_${name} INTERFACE ${M_DEPS} ${M_SYSTEM_DEPS})
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(geo)
add_subdirectory(cl)
add_subdirectory(ski)
add_subdirectory(xc)
add_subdirectory(report)
