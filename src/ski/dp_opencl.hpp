#pragma once
/** The OpenCL backend of the DP: same relaxation order and tie-breaks as solve_dp_serial
 *  (dp.hpp), so it chooses the same line (time within 1e-9 s). */
#include <cstdint>
#include <string>

#include "model/backend_info.hpp"
#include "ski/dp.hpp"

namespace optiline::ski {

/** Device selection and kernel options of the OpenCL backend. */
struct OpenClOptions {
  std::string device_filter;  ///< case-insensitive substring of the device name (empty: best)
  /** Caps the device memory the solver plans with, bytes (0: the device's own limits); tests
   *  use it to force the staged back-pointer path and the too-big refusal. */
  std::uint64_t max_device_bytes = 0;
  /** Edges per work item (the kernel's VW: 1, 2, 4, 8 or 16); 0 picks it from the device (its
   *  preferred double vector width on CPUs, 1 on GPUs and accelerators). */
  int vector_width = 0;
  /** Arithmetic of the DP kernel: double (default: the serial line, time within 1e-9) or float
   *  (about twice the lanes; may pick a line that is slower by a few 1e-6 relative, whose time
   *  is then re-simulated in double; runs on devices without cl_khr_fp64). */
  model::KernelPrecision precision = model::KernelPrecision::kDouble;
};

/** Runs the DP on an OpenCL device; fills `info` (platform, device, options). Throws
 *  core::DeviceError when no usable device exists or an OpenCL call fails. */
DpSolution solve_dp_opencl(const Mesh& mesh, const DpOptions& options,
                           const OpenClOptions& cl_options, model::BackendInfo& info);

}  // namespace optiline::ski
