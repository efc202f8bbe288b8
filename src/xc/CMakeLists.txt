optiline_module(xc DEPS optiline_core optiline_model)
