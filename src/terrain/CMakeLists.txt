optiline_module(terrain DEPS optiline_core SYSTEM_DEPS GDAL::GDAL)
