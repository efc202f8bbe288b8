optiline_module(geo DEPS optiline_core optiline_model SYSTEM_DEPS GeographicLib::GeographicLib)
