# OpenCL backend tests, one ctest entry per test (gtest_discover_tests through optiline_test), so
# a skip is that one test's own GTEST_SKIP and can never hide another test's failure. Each entry
# is a process of its own; PoCL keeps compiled kernels under ~/.cache/pocl, so only the first
# build of a kernel variant pays the LLVM compile. A missing platform skips, or fails where
# OPTILINE_REQUIRE_OPENCL=1 (CI, which installs PoCL).
optiline_test(cl_unit_test LABELS unit SOURCES device_select_test.cpp host_test.cpp
  DEPS optiline_cl)

# Under the asan preset (ASan + LSan) these run clean on PoCL 3.1 with no suppressions: the
# process-wide runtime stays reachable until exit (cl::Runtime::shared), so nothing in the driver
# is reported as leaked.
optiline_test(cl_device_test LABELS opencl SOURCES segment_kernel_test.cpp DEPS optiline_cl)
optiline_test(cl_dp_test LABELS opencl SOURCES dp_parity_test.cpp DEPS optiline_ski optiline_cl)
