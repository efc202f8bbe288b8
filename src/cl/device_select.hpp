#pragma once
/** OpenCL device discovery and the pure choice among the devices found (src/ski/README.md
 *  §Backends: GPU > accelerator > CPU among usable devices, narrowed by --cl-device SUBSTRING). The
 *  choice is a function of plain descriptions so it is unit-tested without hardware. */
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cl/opencl.hpp"

namespace optiline::cl {

/** The kind of an OpenCL device, in the order of preference. */
enum class DeviceKind { kGpu, kAccelerator, kCpu, kOther };

/** "gpu" | "accelerator" | "cpu" | "other". */
const char* device_kind_name(DeviceKind kind);

/** What the selection and the solver need to know about one device. */
struct DeviceDescription {
  std::string platform_name;     ///< CL_PLATFORM_NAME
  std::string platform_version;  ///< CL_PLATFORM_VERSION
  std::string name;              ///< CL_DEVICE_NAME
  std::string vendor;            ///< CL_DEVICE_VENDOR
  std::string driver_version;    ///< CL_DRIVER_VERSION
  std::string device_version;    ///< CL_DEVICE_VERSION ("OpenCL 1.2 ...")
  DeviceKind kind = DeviceKind::kOther;
  bool available = true;                  ///< CL_DEVICE_AVAILABLE
  bool compiler_available = true;         ///< CL_DEVICE_COMPILER_AVAILABLE
  bool double_support = false;            ///< cl_khr_fp64 / CL_DEVICE_DOUBLE_FP_CONFIG != 0
  std::uint64_t global_mem_bytes = 0;     ///< CL_DEVICE_GLOBAL_MEM_SIZE
  std::uint64_t max_alloc_bytes = 0;      ///< CL_DEVICE_MAX_MEM_ALLOC_SIZE
  std::uint64_t max_work_group_size = 0;  ///< CL_DEVICE_MAX_WORK_GROUP_SIZE
  std::uint32_t compute_units = 0;        ///< CL_DEVICE_MAX_COMPUTE_UNITS
  std::uint32_t double_vector_width = 1;  ///< CL_DEVICE_PREFERRED_VECTOR_WIDTH_DOUBLE
  std::uint32_t float_vector_width = 1;   ///< CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT
  cl_platform_id platform_id = nullptr;   ///< null in descriptions built by tests
  cl_device_id device_id = nullptr;       ///< null in descriptions built by tests
};

/** What a caller demands of a device. */
struct DeviceRequirements {
  bool need_double = true;  ///< the double-precision kernel needs cl_khr_fp64
  std::string filter;       ///< case-insensitive substring of "platform / device / vendor / kind"
};

/** The outcome of select_device: the index chosen, or why none was. */
struct DeviceChoice {
  std::optional<std::size_t> index;  ///< into the description list
  std::string reason;                ///< why no device was chosen (empty when one was)
};

/** The text --cl-device is matched against: "platform / device / vendor / kind". */
std::string device_label(const DeviceDescription& d);

/** Why `d` cannot run the solver under `req` (ignoring the filter), or "" when usable. */
std::string unusable_reason(const DeviceDescription& d, const DeviceRequirements& req);

/** Picks the best device: among usable devices matching the filter, the first GPU, else the
 *  first accelerator, else the first CPU, else the first other; enumeration order breaks ties
 *  so the choice is deterministic. */
DeviceChoice select_device(std::span<const DeviceDescription> devices,
                           const DeviceRequirements& req);

/** Every device of every platform. Returns an empty list when there is no platform at all
 *  (no ICD, or CL_PLATFORM_NOT_FOUND_KHR); other OpenCL failures throw core::DeviceError. */
std::vector<DeviceDescription> enumerate_devices();

}  // namespace optiline::cl
