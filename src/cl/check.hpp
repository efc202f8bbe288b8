#pragma once
/** Status checks for OpenCL calls: every call goes through OPTILINE_CL_CHECK so a failure
 *  throws core::DeviceError naming the call text, the status and the source line. */
#include <string>

#include "cl/opencl.hpp"

namespace optiline::cl {

/** The symbolic name of an OpenCL status ("CL_OUT_OF_RESOURCES"), or "status <n>". */
std::string status_name(cl_int status);

/** Throws core::DeviceError("<call> failed: <STATUS> (<file>:<line>)"). */
[[noreturn]] void throw_status(cl_int status, const char* call, const char* file, int line);

}  // namespace optiline::cl

/** Runs an OpenCL call returning cl_int and throws core::DeviceError with its text unless
 *  it returned CL_SUCCESS. */
#define OPTILINE_CL_CHECK(call)                                                     \
  do {                                                                              \
    const cl_int optiline_cl_status_ = (call);                                      \
    if (optiline_cl_status_ != CL_SUCCESS)                                          \
      ::optiline::cl::throw_status(optiline_cl_status_, #call, __FILE__, __LINE__); \
  } while (false)

/** Checks the error out-parameter of an OpenCL create call: `OPTILINE_CL_CHECK_ERR(err, call)`
 *  evaluates `call` (which must write `err`) and throws with the call text on failure. */
#define OPTILINE_CL_CHECK_ERR(err, call)                                                 \
  [&]() {                                                                                \
    cl_int err = CL_SUCCESS;                                                             \
    auto optiline_cl_result_ = (call);                                                   \
    if (err != CL_SUCCESS) ::optiline::cl::throw_status(err, #call, __FILE__, __LINE__); \
    return optiline_cl_result_;                                                          \
  }()
