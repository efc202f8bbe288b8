#include "cl/kernel_source.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"

OPTILINE_DECLARE_EMBEDDED(kernels)

namespace optiline::cl {

std::string fnv1a64_hex(std::string_view data) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : data) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

KernelSource load_kernel(std::string_view name) {
  if (const char* dir = std::getenv("OPTILINE_KERNEL_DIR"); dir != nullptr && *dir != '\0') {
    const std::filesystem::path path = std::filesystem::path(dir) / std::string(name);
    std::string text;
    try {
      text = core::read_file(path, std::size_t{16} << 20);
    } catch (const core::InputError& e) {
      throw core::DeviceError(std::string("OPTILINE_KERNEL_DIR: ") + e.what());
    }
    return {std::string(name), text, "fnv1a64:" + fnv1a64_hex(text), path.string()};
  }
  const auto file = core::find_embedded(embedded::kernels(), name);
  if (!file)
    throw core::DeviceError("kernel '" + std::string(name) + "' is not embedded in this build");
  return {std::string(name), std::string(file->data), "sha256:" + std::string(file->sha256),
          "embedded"};
}

std::string assemble_source(std::span<const Define> defines, const KernelSource& source) {
  std::string out;
  for (const auto& d : defines) out += "#define " + d.name + " " + d.value + "\n";
  out += "#line 1\n";
  out += source.text;
  return out;
}

}  // namespace optiline::cl
