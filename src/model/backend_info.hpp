#pragma once
/** What computed a result: backend, device and why a fallback happened (JSON names in one place:
 *  the engine takes and records these enums, so a result or a request with another name is
 *  refused, and the report never compares strings). */
#include <string>

#include "model/json.hpp"

namespace optiline::model {

/** Where the DP runs: serial, OpenCL, or `auto` (a request only: OpenCL, else serial). */
enum class Backend { kSerial, kOpenCl, kAuto };
OPTILINE_JSON_ENUM(Backend, {{Backend::kSerial, "serial"},
                             {Backend::kOpenCl, "opencl"},
                             {Backend::kAuto, "auto"}})

/** Arithmetic of the OpenCL DP kernel (float re-times the chosen line in double). */
enum class KernelPrecision { kDouble, kFloat };
OPTILINE_JSON_ENUM(KernelPrecision,
                   {{KernelPrecision::kDouble, "double"}, {KernelPrecision::kFloat, "float"}})

/** The OpenCL device's type; kNone (written "") when the serial backend ran. */
enum class DeviceType { kNone, kGpu, kAccelerator, kCpu, kOther };
OPTILINE_JSON_ENUM(DeviceType, {{DeviceType::kNone, ""},
                                {DeviceType::kGpu, "gpu"},
                                {DeviceType::kAccelerator, "accelerator"},
                                {DeviceType::kCpu, "cpu"},
                                {DeviceType::kOther, "other"}})

/** The compute backend that ran (recorded in every ski result and shown in the report). */
struct BackendInfo {
  Backend requested = Backend::kAuto;          ///< what the user asked for
  Backend used = Backend::kSerial;             ///< what ran: serial | opencl (never auto)
  std::string platform;                        ///< OpenCL platform name (empty for serial)
  std::string device;                          ///< OpenCL device name
  DeviceType device_type = DeviceType::kNone;  ///< gpu | accelerator | cpu | other
  std::string driver_version;                  ///< OpenCL driver version string
  std::string build_options;                   ///< kernel build options passed to clBuildProgram
  KernelPrecision precision = KernelPrecision::kDouble;  ///< arithmetic of the DP
  std::string fallback_reason;  ///< why `auto` fell back to serial (empty when it did not)
};
OPTILINE_JSON_TYPE(BackendInfo, requested, used, platform, device, device_type, driver_version,
                   build_options, precision, fallback_reason)

}  // namespace optiline::model
