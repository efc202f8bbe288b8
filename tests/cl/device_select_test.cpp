// Device selection is a pure function over descriptions: tested here without any hardware.
#include "cl/device_select.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace optiline::cl {
namespace {

DeviceDescription dev(std::string name, DeviceKind kind, bool fp64 = true,
                      std::string platform = "Plat") {
  DeviceDescription d;
  d.platform_name = std::move(platform);
  d.name = std::move(name);
  d.vendor = "Vendor";
  d.kind = kind;
  d.double_support = fp64;
  return d;
}

TEST(DeviceSelect, EmptyListHasReason) {
  const auto c = select_device({}, {});
  EXPECT_FALSE(c.index);
  EXPECT_NE(c.reason.find("no OpenCL device"), std::string::npos);
}

TEST(DeviceSelect, RanksGpuOverAcceleratorOverCpu) {
  const std::vector<DeviceDescription> d = {
      dev("cpu0", DeviceKind::kCpu), dev("acc0", DeviceKind::kAccelerator),
      dev("gpu0", DeviceKind::kGpu), dev("gpu1", DeviceKind::kGpu)};
  EXPECT_EQ(select_device(d, {}).index, 2u);  // first GPU in enumeration order
  const std::vector<DeviceDescription> no_gpu = {dev("cpu0", DeviceKind::kCpu),
                                                 dev("acc0", DeviceKind::kAccelerator)};
  EXPECT_EQ(select_device(no_gpu, {}).index, 1u);
  const std::vector<DeviceDescription> cpu_only = {dev("other", DeviceKind::kOther),
                                                   dev("cpu0", DeviceKind::kCpu)};
  EXPECT_EQ(select_device(cpu_only, {}).index, 1u);
}

TEST(DeviceSelect, SkipsDevicesWithoutDoubleWhenRequired) {
  const std::vector<DeviceDescription> d = {dev("gpu-fp32", DeviceKind::kGpu, false),
                                            dev("cpu0", DeviceKind::kCpu, true)};
  EXPECT_EQ(select_device(d, {true, ""}).index, 1u);
  EXPECT_EQ(select_device(d, {false, ""}).index, 0u);
  const std::vector<DeviceDescription> none = {dev("gpu-fp32", DeviceKind::kGpu, false)};
  const auto c = select_device(none, {true, ""});
  EXPECT_FALSE(c.index);
  EXPECT_NE(c.reason.find("gpu-fp32: no double precision"), std::string::npos) << c.reason;
}

TEST(DeviceSelect, SkipsUnavailableAndCompilerless) {
  auto a = dev("gpu-busy", DeviceKind::kGpu);
  a.available = false;
  auto b = dev("gpu-nocc", DeviceKind::kGpu);
  b.compiler_available = false;
  const std::vector<DeviceDescription> d = {a, b, dev("cpu0", DeviceKind::kCpu)};
  EXPECT_EQ(select_device(d, {}).index, 2u);
  const std::vector<DeviceDescription> bad = {a, b};
  const auto c = select_device(bad, {});
  EXPECT_FALSE(c.index);
  EXPECT_NE(c.reason.find("not available"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("compiler"), std::string::npos) << c.reason;
}

TEST(DeviceSelect, FilterIsCaseInsensitiveSubstringOfPlatformDeviceVendorKind) {
  const std::vector<DeviceDescription> d = {
      dev("GeForce GT 650M", DeviceKind::kGpu, true, "NVIDIA CUDA"),
      dev("pthread-skylake", DeviceKind::kCpu, true, "Portable Computing Language")};
  EXPECT_EQ(select_device(d, {true, "PORTABLE"}).index, 1u);
  EXPECT_EQ(select_device(d, {true, "skylake"}).index, 1u);
  EXPECT_EQ(select_device(d, {true, "cpu"}).index, 1u);
  EXPECT_EQ(select_device(d, {true, "650m"}).index, 0u);
  const auto c = select_device(d, {true, "radeon"});
  EXPECT_FALSE(c.index);
  EXPECT_NE(c.reason.find("matches --cl-device 'radeon'"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("pthread-skylake"), std::string::npos) << c.reason;
}

TEST(DeviceSelect, FilterMatchingOnlyUnusableDevicesSaysWhy) {
  const std::vector<DeviceDescription> d = {dev("gpu-fp32", DeviceKind::kGpu, false),
                                            dev("cpu0", DeviceKind::kCpu)};
  const auto c = select_device(d, {true, "gpu-fp32"});
  EXPECT_FALSE(c.index);
  EXPECT_NE(c.reason.find("no usable OpenCL device"), std::string::npos) << c.reason;
}

TEST(DeviceSelect, LabelAndKindNames) {
  EXPECT_STREQ(device_kind_name(DeviceKind::kGpu), "gpu");
  EXPECT_STREQ(device_kind_name(DeviceKind::kAccelerator), "accelerator");
  EXPECT_STREQ(device_kind_name(DeviceKind::kCpu), "cpu");
  EXPECT_EQ(device_label(dev("D", DeviceKind::kCpu, true, "P")), "P / D / Vendor / cpu");
}

}  // namespace
}  // namespace optiline::cl
