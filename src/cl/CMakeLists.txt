optiline_module(cl DEPS optiline_core optiline_model)
