optiline_module(model DEPS optiline_core)
