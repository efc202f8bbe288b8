#pragma once
/** RAII owners of OpenCL objects (in the manner of CLBlast's clpp11.hpp): move-only, released
 *  in the destructor, which only logs a failed release and never throws. */
#include <utility>

#include "cl/opencl.hpp"

namespace optiline::cl {

/** Logs (core::warn) a failed clRelease* from a destructor; never throws. */
void log_release_failure(const char* what, cl_int status) noexcept;

/** Owns one OpenCL object `T` released with `Release`; `what` names it in the log. */
template <typename T, cl_int (*Release)(T)>
class Handle {
 public:
  Handle() = default;
  /** Takes ownership of `object` (may be null). */
  explicit Handle(T object) noexcept : object_(object) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : object_(std::exchange(other.object_, nullptr)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      object_ = std::exchange(other.object_, nullptr);
    }
    return *this;
  }
  /** The raw object, still owned by this handle. */
  T get() const noexcept { return object_; }
  /** True when an object is held. */
  explicit operator bool() const noexcept { return object_ != nullptr; }
  /** Releases the held object (if any) and holds `object` instead. */
  void reset(T object = nullptr) noexcept {
    if (object_ != nullptr) {
      const cl_int status = Release(object_);
      if (status != CL_SUCCESS) log_release_failure(typeid_name(), status);
    }
    object_ = object;
  }

 private:
  static const char* typeid_name() noexcept;
  T object_ = nullptr;
};

/** An owned cl_context. */
using Context = Handle<cl_context, clReleaseContext>;
/** An owned cl_command_queue. */
using Queue = Handle<cl_command_queue, clReleaseCommandQueue>;
/** An owned cl_program. */
using Program = Handle<cl_program, clReleaseProgram>;
/** An owned cl_kernel. */
using Kernel = Handle<cl_kernel, clReleaseKernel>;
/** An owned cl_mem (buffer). */
using Buffer = Handle<cl_mem, clReleaseMemObject>;
/** An owned cl_event. */
using Event = Handle<cl_event, clReleaseEvent>;

template <>
inline const char* Context::typeid_name() noexcept {
  return "clReleaseContext";
}
template <>
inline const char* Queue::typeid_name() noexcept {
  return "clReleaseCommandQueue";
}
template <>
inline const char* Program::typeid_name() noexcept {
  return "clReleaseProgram";
}
template <>
inline const char* Kernel::typeid_name() noexcept {
  return "clReleaseKernel";
}
template <>
inline const char* Buffer::typeid_name() noexcept {
  return "clReleaseMemObject";
}
template <>
inline const char* Event::typeid_name() noexcept {
  return "clReleaseEvent";
}

}  // namespace optiline::cl
