optiline_module(ski DEPS optiline_core optiline_model)
