#pragma once
/** What computed a result: backend, device and why a fallback happened. */
#include <string>

#include "model/json.hpp"

namespace optiline::model {

/** The compute backend that ran (recorded in every ski result and shown in the report). */
struct BackendInfo {
  std::string requested = "auto";  ///< what the user asked for: serial | opencl | auto
  std::string used = "serial";     ///< what ran: serial | opencl
  std::string platform;            ///< OpenCL platform name (empty for serial)
  std::string device;              ///< OpenCL device name
  std::string device_type;         ///< gpu | accelerator | cpu
  std::string driver_version;      ///< OpenCL driver version string
  std::string build_options;       ///< kernel build options passed to clBuildProgram
  std::string precision =
      "double";                 ///< arithmetic of the DP: double | float (float re-times in double)
  std::string fallback_reason;  ///< why `auto` fell back to serial (empty when it did not)
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(BackendInfo, requested, used, platform, device,
                                                device_type, driver_version, build_options,
                                                precision, fallback_reason)

}  // namespace optiline::model
