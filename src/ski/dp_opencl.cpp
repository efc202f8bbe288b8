// OpenCL backend of the ski DP: the paper's Algorithm 4 (R. Debski, AMCS 24(3), 2014, section
// 4.2). One kernel launch per mesh row over all C^2 edges of the row, each work item looping
// over its C predecessor edges; the launches on one in-order queue are the row-to-row barrier.
// Relaxation order and tie-breaks are those of dp.hpp, so the line equals solve_dp_serial's.
//
// Memory: Theta(C^2) on the device for the values (two rows of T, V), back-pointers in a ring of
// `chunk` rows that is streamed back to the host as it fills (Theta(R C^2) on the host only), so
// a mesh whose back-pointers exceed the device's limits is solved in stages; a mesh whose single
// row does not fit is refused with the sizes in the message.
#include "ski/dp_opencl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cl/check.hpp"
#include "cl/handles.hpp"
#include "cl/kernel_source.hpp"
#include "cl/runtime.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"

namespace optiline::ski {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kBuildOptions = "-cl-std=CL1.2";
constexpr std::size_t kMaxGroup = 256;  // SKI_MAX_WGS: the kernel's local counter array

std::string mib(std::uint64_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

cl::Buffer make_buffer(const cl::Runtime& rt, cl_mem_flags flags, std::size_t bytes,
                       void* host = nullptr) {
  return cl::Buffer(OPTILINE_CL_CHECK_ERR(
      err, clCreateBuffer(rt.context(), flags, std::max<std::size_t>(bytes, 1), host, &err)));
}

template <typename T>
void set_arg(cl_kernel kernel, cl_uint index, const T& value) {
  OPTILINE_CL_CHECK(clSetKernelArg(kernel, index, sizeof(T), &value));
}

/** Waits for the queue on every exit path: a non-blocking read must never land in host memory
 *  that an exception has already freed. Errors here are logged only (it runs in unwinding). */
class QueueDrain {
 public:
  explicit QueueDrain(cl_command_queue q) : q_(q) {}
  ~QueueDrain() {
    if (const cl_int s = clFinish(q_); s != CL_SUCCESS) cl::log_release_failure("clFinish", s);
  }
  QueueDrain(const QueueDrain&) = delete;
  QueueDrain& operator=(const QueueDrain&) = delete;

 private:
  cl_command_queue q_;
};

/** The size plan of one solve: how many rows of back-pointers the device ring holds. */
struct Plan {
  std::size_t cells = 0;       // max n_r * n_{r+1}: one row of edges
  std::size_t chunk_rows = 0;  // back-pointer rows held on the device before streaming back
};

Plan plan_memory(const Mesh& mesh, const cl::DeviceDescription& dev, std::uint64_t cap_bytes) {
  const int rows = mesh.row_count();
  Plan p;
  std::size_t max_nodes = 0;
  for (int r = 0; r < rows; ++r) max_nodes = std::max<std::size_t>(max_nodes, mesh.size(r));
  for (int r = 0; r + 1 < rows; ++r)
    p.cells = std::max<std::size_t>(p.cells, static_cast<std::size_t>(mesh.size(r)) *
                                                 static_cast<std::size_t>(mesh.size(r + 1)));
  std::uint64_t max_alloc = dev.max_alloc_bytes;
  std::uint64_t global = dev.global_mem_bytes;
  if (cap_bytes > 0) {
    max_alloc = std::min(max_alloc, cap_bytes);
    global = std::min(global, cap_bytes);
  }
  const std::uint64_t value_bytes = p.cells * sizeof(double);
  std::uint64_t nodes = 0;
  for (int r = 0; r < rows; ++r) nodes += static_cast<std::uint64_t>(mesh.size(r));
  const std::uint64_t fixed = 4 * value_bytes + nodes * sizeof(double) +
                              static_cast<std::uint64_t>(rows) * max_nodes * sizeof(cl_uint);
  const std::uint64_t row_back = p.cells * sizeof(cl_int);
  if (value_bytes > max_alloc || fixed + row_back > global)
    throw core::DeviceError(
        "mesh too big for the OpenCL device: one row of " + std::to_string(p.cells) +
        " edges needs " + mib(value_bytes) + " per value buffer and " + mib(fixed + row_back) +
        " in all; the device allows " + mib(max_alloc) + " per buffer (CL_DEVICE_MAX_MEM_ALLOC_SIZE) and " +
        mib(global) + " in all (CL_DEVICE_GLOBAL_MEM_SIZE)");
  if (p.cells > static_cast<std::size_t>(std::numeric_limits<cl_int>::max()))
    throw core::DeviceError("mesh too big for the OpenCL kernel: " + std::to_string(p.cells) +
                            " edges in one row exceed its 32-bit indices");
  const std::uint64_t edge_rows = static_cast<std::uint64_t>(rows - 1);
  std::uint64_t chunk = std::min<std::uint64_t>(edge_rows, max_alloc / row_back);
  chunk = std::min<std::uint64_t>(chunk, (global - fixed) / row_back);
  chunk = std::min<std::uint64_t>(
      chunk, static_cast<std::uint64_t>(std::numeric_limits<cl_int>::max()) / p.cells);
  p.chunk_rows = static_cast<std::size_t>(std::max<std::uint64_t>(chunk, 1));
  return p;
}

}  // namespace

DpSolution solve_dp_opencl(const Mesh& mesh, const DpOptions& options,
                           const OpenClOptions& cl_options, model::BackendInfo& info) {
  if (options.model != SegmentModelKind::kClosed)
    throw core::DeviceError(
        "the OpenCL kernel implements the closed-form segment model only; the numeric model "
        "runs on the serial backend");
  if (options.exact) {
    // Exact mode keeps a Pareto set of labels of unbounded size per edge, merged and pruned per
    // predecessor: a fixed-shape kernel would need a label cap (and so could lose the optimum).
    // It runs serially, and says so.
    static const bool warned = [] {
      core::warn(
          "exact mode (Pareto labels) runs on the serial backend: its per-edge label sets have "
          "no fixed size for an OpenCL kernel");
      return true;
    }();
    (void)warned;
    info.used = "serial";
    info.fallback_reason =
        "exact mode (Pareto labels per edge) runs serially: the label sets have no fixed size";
    return solve_dp_serial(mesh, options);
  }
  const int rows = mesh.row_count();
  if (rows < 2) throw core::InputError("", "the mesh needs at least two rows");

  cl::Runtime& rt = cl::Runtime::shared(cl::DeviceRequirements{true, cl_options.device_filter});
  const cl::DeviceDescription& dev = rt.device();
  const bool drag = options.skier.k_per_m > 0;
  const std::vector<cl::Define> defines = {{"SKI_DRAG", drag ? "1" : "0"},
                                           {"SKI_MAX_WGS", std::to_string(kMaxGroup)}};
  const auto source = cl::load_kernel("ski_dp.cl");
  cl_program program = rt.program(cl::assemble_source(defines, source), kBuildOptions);
  info.used = "opencl";
  info.platform = dev.platform_name;
  info.device = dev.name;
  info.device_type = cl::device_kind_name(dev.kind);
  info.driver_version = dev.driver_version;
  info.build_options = std::string(kBuildOptions) + " -DSKI_DRAG=" + (drag ? "1" : "0") +
                       " -DSKI_MAX_WGS=" + std::to_string(kMaxGroup) + " (" + source.name +
                       " " + source.hash.substr(0, 19) + ")";
  info.precision = "double";

  const Plan plan = plan_memory(mesh, dev, cl_options.max_device_bytes);
  cl::Kernel kernel(OPTILINE_CL_CHECK_ERR(err, clCreateKernel(program, "ski_dp_row", &err)));
  std::size_t max_group = kMaxGroup;
  {
    std::size_t kernel_group = 0;
    OPTILINE_CL_CHECK(clGetKernelWorkGroupInfo(kernel.get(), dev.device_id,
                                               CL_KERNEL_WORK_GROUP_SIZE, sizeof kernel_group,
                                               &kernel_group, nullptr));
    max_group = std::min<std::size_t>(max_group, std::max<std::size_t>(kernel_group, 1));
  }

  // Node x of every row, concatenated; row r starts at offsets[r].
  std::vector<double> xs;
  std::vector<int> offsets;
  std::size_t max_nodes = 0;
  for (int r = 0; r < rows; ++r) {
    offsets.push_back(static_cast<int>(xs.size()));
    const auto& row = mesh.rows[static_cast<std::size_t>(r)].x_m;
    xs.insert(xs.end(), row.begin(), row.end());
    max_nodes = std::max(max_nodes, row.size());
  }
  const std::size_t edge_rows = static_cast<std::size_t>(rows - 1);
  const std::size_t cells = plan.cells;
  cl::Buffer x_buf = make_buffer(rt, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                                 xs.size() * sizeof(double), xs.data());
  cl::Buffer t_buf[2] = {make_buffer(rt, CL_MEM_READ_WRITE, cells * sizeof(double)),
                         make_buffer(rt, CL_MEM_READ_WRITE, cells * sizeof(double))};
  cl::Buffer v_buf[2] = {make_buffer(rt, CL_MEM_READ_WRITE, cells * sizeof(double)),
                         make_buffer(rt, CL_MEM_READ_WRITE, cells * sizeof(double))};
  cl::Buffer back_buf =
      make_buffer(rt, CL_MEM_WRITE_ONLY, plan.chunk_rows * cells * sizeof(cl_int));
  std::vector<cl_uint> sims_host(edge_rows * max_nodes, 0);
  cl::Buffer sims_buf = make_buffer(rt, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR,
                                    sims_host.size() * sizeof(cl_uint), sims_host.data());

  std::vector<cl_int> back(edge_rows * cells, -1);  // host copy, row e at e * cells
  // The serial engine's Physics, computed the same way so both backends see the same bits.
  const double alpha = options.slope_deg * (M_PI / 180.0);
  const double g_sin_alpha = options.skier.g_mps2 * std::sin(alpha);
  const double g_mu_cos_alpha = options.skier.g_mps2 * options.skier.mu * std::cos(alpha);
  const double p = options.penalty.power;
  const cl_int power_int = (p >= 1 && p <= 8 && p == std::floor(p)) ? static_cast<cl_int>(p) : -1;
  const cl_int no_elim = options.no_elimination ? 1 : 0;
  cl_kernel kh = kernel.get();
  cl_mem x_mem = x_buf.get(), back_mem = back_buf.get(), sims_mem = sims_buf.get();
  set_arg(kh, 0, x_mem);
  set_arg(kh, 14, back_mem);
  set_arg(kh, 16, sims_mem);
  set_arg(kh, 19, no_elim);
  set_arg(kh, 20, g_sin_alpha);
  set_arg(kh, 21, g_mu_cos_alpha);
  set_arg(kh, 22, options.skier.k_per_m);
  set_arg(kh, 23, options.skier.carry);
  set_arg(kh, 24, options.penalty.upper);
  set_arg(kh, 25, options.penalty.lower);
  set_arg(kh, 26, power_int);
  set_arg(kh, 27, p);

  cl_command_queue q = rt.queue();
  QueueDrain drain(q);
  std::size_t chunk_first = 0;  // first edge row held in the device ring
  for (std::size_t e = 0; e < edge_rows; ++e) {
    const int r = static_cast<int>(e);
    const cl_int n_prev = e == 0 ? 0 : mesh.size(r - 1), n_cur = mesh.size(r),
                 n_next = mesh.size(r + 1);
    const cl_int off_prev = e == 0 ? 0 : offsets[e - 1], off_cur = offsets[e],
                 off_next = offsets[e + 1];
    const double y_prev = e == 0 ? 0.0 : mesh.rows[e - 1].y_m, y_cur = mesh.rows[e].y_m,
                 y_next = mesh.rows[e + 1].y_m;
    const std::size_t slot = e - chunk_first;
    const cl_int back_off = static_cast<cl_int>(slot * cells);
    const cl_int sims_off = static_cast<cl_int>(e * max_nodes);
    const cl_int first_row = e == 0 ? 1 : 0;
    cl_mem t_prev = t_buf[(e + 1) % 2].get(), v_prev = v_buf[(e + 1) % 2].get();
    cl_mem t_out = t_buf[e % 2].get(), v_out = v_buf[e % 2].get();
    set_arg(kh, 1, off_prev);
    set_arg(kh, 2, off_cur);
    set_arg(kh, 3, off_next);
    set_arg(kh, 4, n_prev);
    set_arg(kh, 5, n_cur);
    set_arg(kh, 6, n_next);
    set_arg(kh, 7, y_prev);
    set_arg(kh, 8, y_cur);
    set_arg(kh, 9, y_next);
    set_arg(kh, 10, t_prev);
    set_arg(kh, 11, v_prev);
    set_arg(kh, 12, t_out);
    set_arg(kh, 13, v_out);
    set_arg(kh, 15, back_off);
    set_arg(kh, 17, sims_off);
    set_arg(kh, 18, first_row);
    // One work group per node i over its n_next edges, padded to a multiple of 8 (PoCL's
    // vector width for double on AVX-512; a warp fraction on GPUs).
    const std::size_t padded = (static_cast<std::size_t>(n_next) + 7) / 8 * 8;
    const std::size_t local0 = std::min(padded, max_group);
    const std::size_t global[2] = {(static_cast<std::size_t>(n_next) + local0 - 1) / local0 *
                                       local0,
                                   static_cast<std::size_t>(n_cur)};
    const std::size_t local[2] = {local0, 1};
    OPTILINE_CL_CHECK(
        clEnqueueNDRangeKernel(q, kh, 2, nullptr, global, local, 0, nullptr, nullptr));
    const bool ring_full = slot + 1 == plan.chunk_rows;
    if (ring_full || e + 1 == edge_rows) {
      OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, back_mem, CL_FALSE, 0,
                                            (slot + 1) * cells * sizeof(cl_int),
                                            back.data() + chunk_first * cells, 0, nullptr,
                                            nullptr));
      chunk_first = e + 1;
    }
    if (options.progress) {
      OPTILINE_CL_CHECK(clFinish(q));
      options.progress(r + 1, static_cast<int>(edge_rows));
    }
  }
  const std::size_t last = edge_rows - 1;
  const std::size_t n_last = static_cast<std::size_t>(mesh.size(rows - 2)) *
                             static_cast<std::size_t>(mesh.size(rows - 1));
  std::vector<double> t_last(n_last);
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, t_buf[last % 2].get(), CL_FALSE, 0,
                                        n_last * sizeof(double), t_last.data(), 0, nullptr,
                                        nullptr));
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, sims_mem, CL_FALSE, 0,
                                        sims_host.size() * sizeof(cl_uint), sims_host.data(), 0,
                                        nullptr, nullptr));
  OPTILINE_CL_CHECK(clFinish(q));

  std::int64_t simulations = 0;
  for (cl_uint s : sims_host) simulations += s;
  // Answer: least T over the last row's edges, i then j ascending, strict less (dp.hpp).
  double best_t = kInf;
  std::size_t best = 0;
  for (std::size_t c = 0; c < n_last; ++c) {
    if (t_last[c] < best_t) {
      best_t = t_last[c];
      best = c;
    }
  }
  DpSolution none;
  none.simulations = simulations;
  if (!(best_t < kInf)) return none;

  std::vector<int> nodes(static_cast<std::size_t>(rows), 0);
  {
    const int n_end = mesh.size(rows - 1);
    int i = static_cast<int>(best / static_cast<std::size_t>(n_end));
    int j = static_cast<int>(best % static_cast<std::size_t>(n_end));
    for (int e = static_cast<int>(last); e >= 0; --e) {
      nodes[static_cast<std::size_t>(e + 1)] = j;
      nodes[static_cast<std::size_t>(e)] = i;
      if (e == 0) break;
      const int k = back[static_cast<std::size_t>(e) * cells +
                         static_cast<std::size_t>(i) * static_cast<std::size_t>(mesh.size(e + 1)) +
                         static_cast<std::size_t>(j)];
      if (k < 0) throw core::DeviceError("OpenCL DP: broken back-pointer chain at row " +
                                         std::to_string(e));
      j = i;
      i = k;
    }
  }
  // Per-node times and speeds from the re-simulation oracle (the same closed form on the host);
  // the total is the device's own sum, which parity tests compare with the serial one.
  DpSolution sol = simulate_line(mesh, options, nodes);
  if (!sol.feasible)
    throw core::DeviceError("OpenCL DP: the chosen line does not re-simulate as feasible");
  sol.time_s = best_t;
  sol.simulations = simulations;
  return sol;
}

}  // namespace optiline::ski
