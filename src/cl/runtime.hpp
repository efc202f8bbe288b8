#pragma once
/** One OpenCL device with its context, in-order queue and program cache. Programs are cached
 *  by device + source hash + build options (CLBlast's compile cache), so a process builds each
 *  kernel once: PoCL compiles with LLVM at first use, which costs a second or more. */
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

#include "cl/device_select.hpp"
#include "cl/handles.hpp"

namespace optiline::cl {

/** A device ready to run kernels. Not copyable; thread-safe for program() only. */
class Runtime {
 public:
  /** Creates the context and queue for `device` (which must carry real ids). */
  explicit Runtime(DeviceDescription device);
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  /** The device this runtime drives. */
  const DeviceDescription& device() const noexcept { return device_; }
  /** The context (owned by the runtime). */
  cl_context context() const noexcept { return context_.get(); }
  /** The in-order command queue (owned by the runtime). */
  cl_command_queue queue() const noexcept { return queue_.get(); }

  /** The program built from `source` with `options`, built on first request and cached.
   *  Throws core::DeviceError with the build log when compilation fails. */
  cl_program program(const std::string& source, const std::string& options);

  /** Number of clBuildProgram calls this runtime made (the cache's misses). */
  int builds() const noexcept { return builds_; }

  /** The process-wide runtime for the best device under `req` (select_device), created on first
   *  use and kept until exit, so repeated solves and tests reuse one context and its programs.
   *  Throws core::DeviceError with the reason when no device is usable. */
  static Runtime& shared(const DeviceRequirements& req);

 private:
  DeviceDescription device_;
  Context context_;
  Queue queue_;
  std::mutex mutex_;
  std::map<std::tuple<std::string, std::string>, Program> programs_;  // (assembled source, options)
  int builds_ = 0;
};

/** The build log of `program` for `device` (empty if none). */
std::string build_log(cl_program program, cl_device_id device);

}  // namespace optiline::cl
