# One library per module (OSRM style). Dependency direction:
#   cli -> report, render, sim, export -> coach -> xc, ski -> geo, terrain, cl, model -> core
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

# A shared library that optiline opens with dlopen rather than links (libOSMesa, librsvg, libgdal:
# each loads dozens of libraries at start-up): its soname (lib*.so.MAJOR), read from the
# development symlink, becomes a compile definition.
function(optiline_soname var lib hints)
  find_library(_lib_${lib} NAMES ${lib} HINTS ${hints} REQUIRED)
  file(READ_SYMLINK "${_lib_${lib}}" _so)
  get_filename_component(_so "${_so}" NAME)
  string(REGEX REPLACE "^(lib.+\\.so\\.[0-9]+).*$" "\\1" _so "${_so}")  # lib.so.MAJOR
  set(${var} "${_so}" PARENT_SCOPE)
endfunction()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(geo)
add_subdirectory(terrain)
add_subdirectory(cl)
add_subdirectory(ski)
add_subdirectory(coach)
add_subdirectory(sim)
add_subdirectory(xc)
add_subdirectory(export)
add_subdirectory(templating)
add_subdirectory(report)
add_subdirectory(batch)
