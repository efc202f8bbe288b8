// Host-side helpers that need no device: status names, the check macro, source assembly.
#include <gtest/gtest.h>

#include <array>

#include "cl/check.hpp"
#include "cl/kernel_source.hpp"
#include "core/errors.hpp"

namespace optiline::cl {
namespace {

TEST(ClCheck, StatusNames) {
  EXPECT_EQ(status_name(CL_SUCCESS), "CL_SUCCESS");
  EXPECT_EQ(status_name(CL_BUILD_PROGRAM_FAILURE), "CL_BUILD_PROGRAM_FAILURE");
  EXPECT_EQ(status_name(CL_INVALID_KERNEL_ARGS), "CL_INVALID_KERNEL_ARGS");
  EXPECT_EQ(status_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR");
  EXPECT_EQ(status_name(-12345), "status -12345");
}

cl_int fails() { return CL_OUT_OF_RESOURCES; }
cl_int succeeds() { return CL_SUCCESS; }

TEST(ClCheck, MacroThrowsDeviceErrorWithCallText) {
  EXPECT_NO_THROW(OPTILINE_CL_CHECK(succeeds()));
  try {
    OPTILINE_CL_CHECK(fails());
    FAIL() << "no throw";
  } catch (const core::DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fails() failed: CL_OUT_OF_RESOURCES"), std::string::npos) << what;
    EXPECT_NE(what.find("host_test.cpp:"), std::string::npos) << what;
  }
}

int* create_with_err(cl_int* err, cl_int value) {
  *err = value;
  static int object = 0;
  return &object;
}

TEST(ClCheck, ErrOutParameterMacro) {
  EXPECT_NE(OPTILINE_CL_CHECK_ERR(err, create_with_err(&err, CL_SUCCESS)), nullptr);
  EXPECT_THROW(OPTILINE_CL_CHECK_ERR(err, create_with_err(&err, CL_INVALID_VALUE)),
               core::DeviceError);
}

TEST(KernelSource, DefinesPrecedeTextAndLineIsReset) {
  const KernelSource src{"k.cl", "#ifndef A\n#define A 0\n#endif\nkernel void f() {}\n", "x",
                         "embedded"};
  const std::array<Define, 2> defs{{{"A", "1"}, {"B", "2.5"}}};
  const std::string out = assemble_source(defs, src);
  EXPECT_EQ(out.rfind("#define A 1\n#define B 2.5\n#line 1\n", 0), 0u) << out;
  EXPECT_NE(out.find("kernel void f()"), std::string::npos);
}

TEST(KernelSource, EmbeddedKernelIsPresentWithSha256) {
  const auto k = load_kernel("ski_dp.cl");
  EXPECT_NE(k.text.find("__kernel void ski_dp_row"), std::string::npos);
  EXPECT_EQ(k.hash.rfind("sha256:", 0), 0u);
  EXPECT_EQ(k.hash.size(), 7u + 64u);
  EXPECT_THROW(load_kernel("no_such_kernel.cl"), core::DeviceError);
}

TEST(KernelSource, Fnv1aKnownValues) {
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace optiline::cl
