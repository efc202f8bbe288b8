optiline_module(core SYSTEM_DEPS nlohmann_json::nlohmann_json GeographicLib::GeographicLib
                 ${CMAKE_DL_LIBS})
target_compile_definitions(optiline_core PUBLIC OPTILINE_VERSION="${PROJECT_VERSION}"
  OPTILINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
