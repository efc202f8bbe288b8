optiline_module(cl DEPS optiline_core optiline_model optiline_kernels SYSTEM_DEPS OpenCL::OpenCL)
