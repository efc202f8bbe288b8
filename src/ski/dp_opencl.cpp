#include "ski/dp_opencl.hpp"

#include "core/errors.hpp"

namespace optiline::ski {

DpSolution solve_dp_opencl(const Mesh& /*mesh*/, const DpOptions& /*options*/,
                           const OpenClOptions& /*cl_options*/, model::BackendInfo& info) {
  info.used = "serial";
  throw core::DeviceError("the OpenCL backend is not built in this version");
}

}  // namespace optiline::ski
