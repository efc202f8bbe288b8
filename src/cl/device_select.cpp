#include "cl/device_select.hpp"

#include <algorithm>
#include <cctype>

#include "cl/check.hpp"

namespace optiline::cl {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int kind_rank(DeviceKind k) {
  switch (k) {
    case DeviceKind::kGpu:
      return 0;
    case DeviceKind::kAccelerator:
      return 1;
    case DeviceKind::kCpu:
      return 2;
    case DeviceKind::kOther:
      break;
  }
  return 3;
}

std::string platform_string(cl_platform_id p, cl_platform_info what) {
  std::size_t size = 0;
  OPTILINE_CL_CHECK(clGetPlatformInfo(p, what, 0, nullptr, &size));
  std::string s(size, '\0');
  OPTILINE_CL_CHECK(clGetPlatformInfo(p, what, size, s.data(), nullptr));
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::string device_string(cl_device_id d, cl_device_info what) {
  std::size_t size = 0;
  OPTILINE_CL_CHECK(clGetDeviceInfo(d, what, 0, nullptr, &size));
  std::string s(size, '\0');
  OPTILINE_CL_CHECK(clGetDeviceInfo(d, what, size, s.data(), nullptr));
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

template <typename T>
T device_value(cl_device_id d, cl_device_info what) {
  T value{};
  OPTILINE_CL_CHECK(clGetDeviceInfo(d, what, sizeof(T), &value, nullptr));
  return value;
}

}  // namespace

const char* device_kind_name(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::kGpu:
      return "gpu";
    case DeviceKind::kAccelerator:
      return "accelerator";
    case DeviceKind::kCpu:
      return "cpu";
    case DeviceKind::kOther:
      break;
  }
  return "other";
}

std::string device_label(const DeviceDescription& d) {
  return d.platform_name + " / " + d.name + " / " + d.vendor + " / " + device_kind_name(d.kind);
}

std::string unusable_reason(const DeviceDescription& d, const DeviceRequirements& req) {
  if (!d.available) return "device not available";
  if (!d.compiler_available) return "no OpenCL C compiler for the device";
  if (req.need_double && !d.double_support) return "no double precision (cl_khr_fp64)";
  return "";
}

DeviceChoice select_device(std::span<const DeviceDescription> devices,
                           const DeviceRequirements& req) {
  if (devices.empty()) return {std::nullopt, "no OpenCL device found"};
  const std::string filter = lower(req.filter);
  std::optional<std::size_t> best;
  std::string rejected;
  std::size_t matching = 0;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const auto& d = devices[i];
    if (!filter.empty() && lower(device_label(d)).find(filter) == std::string::npos) continue;
    ++matching;
    if (auto why = unusable_reason(d, req); !why.empty()) {
      if (!rejected.empty()) rejected += "; ";
      rejected += d.name + ": " + why;
      continue;
    }
    if (!best || kind_rank(d.kind) < kind_rank(devices[*best].kind)) best = i;
  }
  if (best) return {best, ""};
  if (matching == 0) {
    std::string names;
    for (const auto& d : devices) names += (names.empty() ? "" : ", ") + d.name;
    return {std::nullopt,
            "no OpenCL device matches --cl-device '" + req.filter + "' (devices: " + names + ")"};
  }
  return {std::nullopt, "no usable OpenCL device (" + rejected + ")"};
}

std::vector<DeviceDescription> enumerate_devices() {
  cl_uint n_platforms = 0;
  const cl_int status = clGetPlatformIDs(0, nullptr, &n_platforms);
  if (status == -1001 /* CL_PLATFORM_NOT_FOUND_KHR */ || (status == CL_SUCCESS && n_platforms == 0))
    return {};
  if (status != CL_SUCCESS)
    throw_status(status, "clGetPlatformIDs(0, nullptr, &n_platforms)", __FILE__, __LINE__);
  std::vector<cl_platform_id> platforms(n_platforms);
  OPTILINE_CL_CHECK(clGetPlatformIDs(n_platforms, platforms.data(), nullptr));
  std::vector<DeviceDescription> out;
  for (cl_platform_id p : platforms) {
    cl_uint n_devices = 0;
    const cl_int dstatus = clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &n_devices);
    if (dstatus == CL_DEVICE_NOT_FOUND || n_devices == 0) continue;
    if (dstatus != CL_SUCCESS)
      throw_status(dstatus, "clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &n_devices)",
                   __FILE__, __LINE__);
    std::vector<cl_device_id> ids(n_devices);
    OPTILINE_CL_CHECK(clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, n_devices, ids.data(), nullptr));
    const std::string pname = platform_string(p, CL_PLATFORM_NAME);
    const std::string pversion = platform_string(p, CL_PLATFORM_VERSION);
    for (cl_device_id id : ids) {
      DeviceDescription d;
      d.platform_name = pname;
      d.platform_version = pversion;
      d.name = device_string(id, CL_DEVICE_NAME);
      d.vendor = device_string(id, CL_DEVICE_VENDOR);
      d.driver_version = device_string(id, CL_DRIVER_VERSION);
      d.device_version = device_string(id, CL_DEVICE_VERSION);
      const auto type = device_value<cl_device_type>(id, CL_DEVICE_TYPE);
      d.kind = (type & CL_DEVICE_TYPE_GPU)           ? DeviceKind::kGpu
               : (type & CL_DEVICE_TYPE_ACCELERATOR) ? DeviceKind::kAccelerator
               : (type & CL_DEVICE_TYPE_CPU)         ? DeviceKind::kCpu
                                                     : DeviceKind::kOther;
      d.available = device_value<cl_bool>(id, CL_DEVICE_AVAILABLE) == CL_TRUE;
      d.compiler_available = device_value<cl_bool>(id, CL_DEVICE_COMPILER_AVAILABLE) == CL_TRUE;
      d.double_support = device_value<cl_device_fp_config>(id, CL_DEVICE_DOUBLE_FP_CONFIG) != 0;
      d.global_mem_bytes = device_value<cl_ulong>(id, CL_DEVICE_GLOBAL_MEM_SIZE);
      d.max_alloc_bytes = device_value<cl_ulong>(id, CL_DEVICE_MAX_MEM_ALLOC_SIZE);
      d.max_work_group_size = device_value<std::size_t>(id, CL_DEVICE_MAX_WORK_GROUP_SIZE);
      d.compute_units = device_value<cl_uint>(id, CL_DEVICE_MAX_COMPUTE_UNITS);
      d.double_vector_width = device_value<cl_uint>(id, CL_DEVICE_PREFERRED_VECTOR_WIDTH_DOUBLE);
      d.float_vector_width = device_value<cl_uint>(id, CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT);
      d.platform_id = p;
      d.device_id = id;
      out.push_back(std::move(d));
    }
  }
  return out;
}

}  // namespace optiline::cl
