optiline_module(report DEPS optiline_core optiline_model)
