#pragma once
/** OpenCL C sources: the .cl files of kernels/ embedded at build time (cmake/embed.cmake), or
 *  read from $OPTILINE_KERNEL_DIR when a developer sets it, and the CLBlast-style assembly that
 *  prepends device #defines to kernels carrying #ifndef defaults. */
#include <span>
#include <string>
#include <string_view>

namespace optiline::cl {

/** A kernel source file and where it came from. */
struct KernelSource {
  std::string name;    ///< base name, e.g. "ski_dp.cl"
  std::string text;    ///< OpenCL C text
  std::string hash;    ///< "sha256:<hex>" (embedded) or "fnv1a64:<hex>" (read from disk)
  std::string origin;  ///< "embedded" or the path it was read from
};

/** One `#define NAME VALUE` line put in front of a kernel. */
struct Define {
  std::string name;
  std::string value;
};

/** The kernel `name`: from $OPTILINE_KERNEL_DIR/<name> when that variable is set (developer
 *  override: edit kernels without rebuilding), else the embedded copy. Throws
 *  core::DeviceError when it is in neither place. */
KernelSource load_kernel(std::string_view name);

/** "#define A 1\n#define B 2\n#line 1\n" + text: the defines override the file's #ifndef
 *  defaults, and #line keeps compiler messages pointing at the file's own line numbers. */
std::string assemble_source(std::span<const Define> defines, const KernelSource& source);

/** 64-bit FNV-1a of `data` as 16 hex digits (a cache key, not a cryptographic hash). */
std::string fnv1a64_hex(std::string_view data);

}  // namespace optiline::cl
