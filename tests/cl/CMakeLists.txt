# OpenCL backend tests. Device-free unit tests go through optiline_test (one ctest entry per
# test). The device tests run as ONE ctest entry per executable, so one process reuses one
# context and its built programs: PoCL compiles each kernel with LLVM at first use.
optiline_test(cl_unit_test LABELS unit SOURCES device_select_test.cpp host_test.cpp
  DEPS optiline_cl)

# Under the asan preset (ASan + LSan) these run clean on PoCL 3.1 with no suppressions: the
# process-wide runtime stays reachable until exit (cl::Runtime::shared), so nothing in the driver
# is reported as leaked.
function(optiline_cl_device_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE optiline_warnings GTest::gtest GTest::gtest_main ${T_DEPS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}"
                             "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE OPTILINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             OPTILINE_SHARED_DIR="${OPTILINE_SHARED_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600
                       SKIP_REGULAR_EXPRESSION "no OpenCL platform")
endfunction()

optiline_cl_device_test(cl_device_test LABELS opencl SOURCES segment_kernel_test.cpp
  DEPS optiline_cl)

optiline_cl_device_test(cl_dp_test LABELS opencl SOURCES dp_parity_test.cpp
  DEPS optiline_ski optiline_cl)
