#pragma once
/** The one place that includes the OpenCL C API: pins the 1.2 API level so the code builds
 *  against any ICD and runs on OpenCL 1.2 drivers (PoCL, older GPU stacks). */
#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 120
#endif
#ifndef CL_USE_DEPRECATED_OPENCL_1_2_APIS
#define CL_USE_DEPRECATED_OPENCL_1_2_APIS
#endif
#include <CL/cl.h>
