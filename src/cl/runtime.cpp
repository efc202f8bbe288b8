#include "cl/runtime.hpp"

#include <vector>

#include "cl/check.hpp"
#include "cl/kernel_source.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"

namespace optiline::cl {

void log_release_failure(const char* what, cl_int status) noexcept {
  try {
    core::warn(std::string(what) + " failed: " + status_name(status));
  } catch (...) {  // a destructor must not throw, not even bad_alloc
  }
}

std::string build_log(cl_program program, cl_device_id device) {
  std::size_t size = 0;
  if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &size) !=
          CL_SUCCESS ||
      size == 0)
    return "";
  std::string log(size, '\0');
  if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, size, log.data(), nullptr) !=
      CL_SUCCESS)
    return "";
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

Runtime::Runtime(DeviceDescription device) : device_(std::move(device)) {
  if (device_.device_id == nullptr) throw core::DeviceError("Runtime: device has no OpenCL id");
  cl_device_id id = device_.device_id;
  const cl_context_properties props[] = {
      CL_CONTEXT_PLATFORM, reinterpret_cast<cl_context_properties>(device_.platform_id), 0};
  context_.reset(
      OPTILINE_CL_CHECK_ERR(err, clCreateContext(props, 1, &id, nullptr, nullptr, &err)));
  queue_.reset(OPTILINE_CL_CHECK_ERR(err, clCreateCommandQueue(context_.get(), id, 0, &err)));
}

cl_program Runtime::program(const std::string& source, const std::string& options) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Keyed by the whole assembled text (not only its hash): exact, and a few kernel variants of
  // some tens of kilobytes cost nothing to keep.
  auto key = std::make_tuple(source, options);
  if (auto it = programs_.find(key); it != programs_.end()) return it->second.get();
  const char* text = source.c_str();
  const std::size_t length = source.size();
  Program program(OPTILINE_CL_CHECK_ERR(
      err, clCreateProgramWithSource(context_.get(), 1, &text, &length, &err)));
  cl_device_id id = device_.device_id;
  ++builds_;
  const cl_int status = clBuildProgram(program.get(), 1, &id, options.c_str(), nullptr, nullptr);
  if (status != CL_SUCCESS) {
    const std::string log = build_log(program.get(), id);
    throw core::DeviceError("clBuildProgram(program, 1, &device, \"" + options +
                            "\", nullptr, nullptr) failed: " + status_name(status) + " on " +
                            device_.name + (log.empty() ? "" : "; build log:\n" + log));
  }
  cl_program raw = program.get();
  programs_.emplace(std::move(key), std::move(program));
  return raw;
}

Runtime& Runtime::shared(const DeviceRequirements& req) {
  static std::mutex mutex;
  // Deliberately never destroyed: releasing contexts from static destructors races with the
  // driver's own teardown (PoCL, ICD loader). Still reachable, so leak checkers stay quiet.
  static auto* runtimes = new std::map<std::pair<std::string, bool>, std::unique_ptr<Runtime>>();
  std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(req.filter, req.need_double);
  if (auto it = runtimes->find(key); it != runtimes->end()) return *it->second;
  const auto devices = enumerate_devices();
  if (devices.empty()) throw core::DeviceError("no OpenCL platform found (no ICD installed)");
  const auto choice = select_device(devices, req);
  if (!choice.index) throw core::DeviceError(choice.reason);
  auto runtime = std::make_unique<Runtime>(devices[*choice.index]);
  Runtime& ref = *runtime;
  runtimes->emplace(key, std::move(runtime));
  return ref;
}

}  // namespace optiline::cl
