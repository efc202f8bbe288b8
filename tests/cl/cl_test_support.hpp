#pragma once
/** Shared helpers of the OpenCL tests: one runtime (context, queue, program cache) per test
 *  process, and buffer round trips. Tests skip only when no OpenCL platform exists at all. */
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "cl/check.hpp"
#include "cl/device_select.hpp"
#include "cl/handles.hpp"
#include "cl/runtime.hpp"

namespace optiline::cl::test {

/** The process-wide double-capable runtime, or nullptr when there is no OpenCL platform. */
inline Runtime* runtime_or_null() {
  static const bool have_platform = !enumerate_devices().empty();
  if (!have_platform) return nullptr;
  return &Runtime::shared(DeviceRequirements{true, ""});
}

/** True where a missing OpenCL platform must fail the tests instead of skipping them: CI sets
 *  OPTILINE_REQUIRE_OPENCL=1 (.ci/setup test installs PoCL, so a skip there would hide a
 *  broken installation). */
inline bool opencl_required() {
  const char* v = std::getenv("OPTILINE_REQUIRE_OPENCL");
  return v != nullptr && std::string(v) == "1";
}

/** Skips the current test (with a message) when there is no OpenCL platform, or fails it when
 *  OPTILINE_REQUIRE_OPENCL=1. */
#define OPTILINE_REQUIRE_OPENCL(rt)                                                   \
  ::optiline::cl::Runtime* rt = ::optiline::cl::test::runtime_or_null();              \
  if (rt == nullptr && ::optiline::cl::test::opencl_required())                       \
    FAIL() << "no OpenCL platform, and OPTILINE_REQUIRE_OPENCL=1 says there must be"; \
  if (rt == nullptr) GTEST_SKIP() << "no OpenCL platform on this machine (no ICD)"

/** A device buffer initialised from `data`. */
template <typename T>
Buffer upload(Runtime& rt, const std::vector<T>& data) {
  return Buffer(OPTILINE_CL_CHECK_ERR(
      err, clCreateBuffer(rt.context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR,
                          data.size() * sizeof(T), const_cast<T*>(data.data()), &err)));
}

/** Reads `n` elements back (blocking). */
template <typename T>
std::vector<T> download(Runtime& rt, const Buffer& buf, std::size_t n) {
  std::vector<T> out(n);
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(rt.queue(), buf.get(), CL_TRUE, 0, n * sizeof(T),
                                        out.data(), 0, nullptr, nullptr));
  return out;
}

}  // namespace optiline::cl::test
