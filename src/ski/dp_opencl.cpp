// OpenCL backend of the ski DP: the paper's Algorithm 4 (R. Debski, AMCS 24(3), 2014, section
// 4.2). One kernel launch per mesh row over all C^2 edges of the row, each work item looping
// over its C predecessor edges; the launches on one in-order queue are the row-to-row barrier.
// Relaxation order and tie-breaks are those of dp.hpp, so the line equals solve_dp_serial's.
//
// Memory: Theta(C^2) on the device for the values (two rows of T, carry * V and the edge's unit
// vector), back-pointers in a ring of
// `chunk` rows that is streamed back to the host as it fills (Theta(R C^2) on the host only), so
// a mesh whose back-pointers exceed the device's limits is solved in stages; a mesh whose single
// row does not fit is refused with the sizes in the message.
#include "ski/dp_opencl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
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
constexpr std::size_t kCpuGroup = 8;  // work-group size along i on CPU devices

std::string mib(std::uint64_t bytes) {
  if (bytes < (std::uint64_t{10} << 10)) return std::to_string(bytes) + " B";
  if (bytes < (std::uint64_t{10} << 20)) return std::to_string((bytes + 1023) >> 10) + " KiB";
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

/** Row layout of one solve: rows of x and of every value buffer padded to a multiple of VW. */
struct Layout {
  int vw = 1;
  std::vector<int> n, stride, x_offset;  // per mesh row
  std::size_t cells = 0;                 // max over edge rows of n(e) * stride(e + 1)
  std::size_t x_size = 0;                // padded nodes in all
  std::size_t max_nodes = 0;             // max n(r)
  std::size_t chunk_rows = 0;  // back-pointer rows held on the device before streaming back
};

Layout make_layout(const Mesh& mesh, int vw) {
  Layout lay;
  lay.vw = vw;
  const int rows = mesh.row_count();
  for (int r = 0; r < rows; ++r) {
    const int n = mesh.size(r);
    lay.n.push_back(n);
    lay.stride.push_back((n + vw - 1) / vw * vw);
    lay.x_offset.push_back(static_cast<int>(lay.x_size));
    lay.x_size += static_cast<std::size_t>(lay.stride.back());
    lay.max_nodes = std::max<std::size_t>(lay.max_nodes, static_cast<std::size_t>(n));
  }
  for (int e = 0; e + 1 < rows; ++e)
    lay.cells = std::max<std::size_t>(lay.cells, static_cast<std::size_t>(lay.n[e]) *
                                                     static_cast<std::size_t>(lay.stride[e + 1]));
  return lay;
}

/** Checks the device limits and sizes the back-pointer ring; refuses a mesh whose single row
 *  does not fit. `cap_bytes` (tests) lowers the limits. */
void plan_memory(Layout& lay, int rows, const cl::DeviceDescription& dev, std::uint64_t cap_bytes,
                 std::size_t real_bytes) {
  std::uint64_t max_alloc = dev.max_alloc_bytes;
  std::uint64_t global = dev.global_mem_bytes;
  if (cap_bytes > 0) {
    max_alloc = std::min(max_alloc, cap_bytes);
    global = std::min(global, cap_bytes);
  }
  const std::uint64_t value_bytes = lay.cells * real_bytes;
  // Two rows (ping-pong) of four values: T, carry * V, and the unit direction.
  const std::uint64_t fixed = 8 * value_bytes + lay.x_size * real_bytes +
                              static_cast<std::uint64_t>(rows) * lay.max_nodes * sizeof(cl_uint);
  const std::uint64_t row_back = lay.cells * sizeof(cl_int);
  if (value_bytes > max_alloc || fixed + row_back > global)
    throw core::DeviceError("mesh too big for the OpenCL device: one row of " +
                            std::to_string(lay.cells) + " edges needs " + mib(value_bytes) +
                            " per value buffer and " + mib(fixed + row_back) +
                            " in all; the device allows " + mib(max_alloc) +
                            " per buffer (CL_DEVICE_MAX_MEM_ALLOC_SIZE) and " + mib(global) +
                            " in all (CL_DEVICE_GLOBAL_MEM_SIZE)");
  if (lay.cells > static_cast<std::size_t>(std::numeric_limits<cl_int>::max()))
    throw core::DeviceError("mesh too big for the OpenCL kernel: " + std::to_string(lay.cells) +
                            " edges in one row exceed its 32-bit indices");
  const std::uint64_t edge_rows = static_cast<std::uint64_t>(rows - 1);
  std::uint64_t chunk = std::min<std::uint64_t>(edge_rows, max_alloc / row_back);
  chunk = std::min<std::uint64_t>(chunk, (global - fixed) / row_back);
  chunk = std::min<std::uint64_t>(
      chunk, static_cast<std::uint64_t>(std::numeric_limits<cl_int>::max()) / lay.cells);
  lay.chunk_rows = static_cast<std::size_t>(std::max<std::uint64_t>(chunk, 1));
}

int pick_vector_width(const cl::DeviceDescription& dev, int requested, bool single) {
  int vw = requested;
  if (vw == 0)
    vw = dev.kind == cl::DeviceKind::kCpu
             ? static_cast<int>(single ? dev.float_vector_width : dev.double_vector_width)
             : 1;
  for (int ok : {16, 8, 4, 2, 1})
    if (vw >= ok) return ok;
  return 1;
}

/** The DP on the device in precision Real (double: exact parity; float: the named fast option,
 *  whose line is re-timed in double). */
template <typename Real>
DpSolution run_dp(const Mesh& mesh, const DpOptions& options, const OpenClOptions& cl_options,
                  model::BackendInfo& info) {
  constexpr bool kFloat = std::is_same_v<Real, float>;
  const int rows = mesh.row_count();
  cl::Runtime& rt = cl::Runtime::shared(cl::DeviceRequirements{!kFloat, cl_options.device_filter});
  const cl::DeviceDescription& dev = rt.device();
  const int vw = pick_vector_width(dev, cl_options.vector_width, kFloat);
  const bool cpu = dev.kind == cl::DeviceKind::kCpu;
  const bool drag = options.skier.k_per_m > 0;
  const std::vector<cl::Define> defines = {{"VW", std::to_string(vw)},
                                           {"SKI_DRAG", drag ? "1" : "0"},
                                           {"SKI_FLOAT", kFloat ? "1" : "0"}};
  const auto source = cl::load_kernel("ski_dp.cl");
  cl_program program = rt.program(cl::assemble_source(defines, source), kBuildOptions);
  info.used = "opencl";
  info.platform = dev.platform_name;
  info.device = dev.name;
  info.device_type = cl::device_kind_name(dev.kind);
  info.driver_version = dev.driver_version;
  info.build_options = std::string(kBuildOptions) + " -DVW=" + std::to_string(vw) +
                       " -DSKI_DRAG=" + (drag ? "1" : "0") +
                       " -DSKI_FLOAT=" + (kFloat ? "1" : "0") + " (" + source.name + " " +
                       source.hash.substr(0, 19) + ")";
  info.precision = kFloat ? "float" : "double";

  Layout lay = make_layout(mesh, vw);
  plan_memory(lay, rows, dev, cl_options.max_device_bytes, sizeof(Real));
  cl::Kernel kernel(OPTILINE_CL_CHECK_ERR(err, clCreateKernel(program, "ski_dp_row", &err)));

  // Node x of every row, each row padded to its stride by repeating its last node.
  std::vector<Real> xs(lay.x_size, Real{0});
  for (int r = 0; r < rows; ++r) {
    const auto& row = mesh.rows[static_cast<std::size_t>(r)].x_m;
    for (int q = 0; q < lay.stride[r]; ++q)
      xs[static_cast<std::size_t>(lay.x_offset[r] + q)] =
          static_cast<Real>(row[static_cast<std::size_t>(std::min(q, lay.n[r] - 1))]);
  }
  const std::size_t edge_rows = static_cast<std::size_t>(rows - 1);
  const std::size_t cells = lay.cells;
  cl::Buffer x_buf =
      make_buffer(rt, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, xs.size() * sizeof(Real), xs.data());
  // values[side][q]: q = T, carry * V, ux, uy; side alternates per row (ping-pong).
  cl::Buffer values[2][4];
  for (auto& side : values)
    for (auto& b : side) b = make_buffer(rt, CL_MEM_READ_WRITE, cells * sizeof(Real));
  cl::Buffer back_buf = make_buffer(rt, CL_MEM_WRITE_ONLY, lay.chunk_rows * cells * sizeof(cl_int));
  std::vector<cl_uint> sims_host(edge_rows * lay.max_nodes, 0);
  cl::Buffer sims_buf = make_buffer(rt, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR,
                                    sims_host.size() * sizeof(cl_uint), sims_host.data());

  std::vector<cl_int> back(edge_rows * cells, -1);  // host copy, edge row e at e * cells
  // The serial engine's Physics, computed the same way so both backends see the same bits.
  const double alpha = options.slope_deg * (M_PI / 180.0);
  const Real g_sin_alpha = static_cast<Real>(options.skier.g_mps2 * std::sin(alpha));
  const Real g_mu_cos_alpha =
      static_cast<Real>(options.skier.g_mps2 * options.skier.mu * std::cos(alpha));
  const double p = options.penalty.power;
  const cl_int power_int = (p >= 1 && p <= 8 && p == std::floor(p)) ? static_cast<cl_int>(p) : -1;
  const cl_int no_elim = options.no_elimination ? 1 : 0;
  cl_kernel kh = kernel.get();
  cl_mem x_mem = x_buf.get(), back_mem = back_buf.get(), sims_mem = sims_buf.get();
  // Argument indices of ski_dp_row, in kernel order.
  enum : cl_uint {
    kX,
    kOffCur,
    kOffNext,
    kNPrev,
    kNCur,
    kNNext,
    kStrideCur,
    kStrideNext,
    kYCur,
    kYNext,
    kValuesIn,
    kValuesOut = kValuesIn + 4,
    kBack = kValuesOut + 4,
    kBackOff,
    kSims,
    kSimsOff,
    kFirstRow,
    kNoElimination,
    kGSinAlpha,
    kGMuCosAlpha,
    kKDrag,
    kCarry,
    kUpper,
    kLower,
    kPowerInt,
    kPower
  };
  set_arg(kh, kX, x_mem);
  set_arg(kh, kBack, back_mem);
  set_arg(kh, kSims, sims_mem);
  set_arg(kh, kNoElimination, no_elim);
  set_arg(kh, kGSinAlpha, g_sin_alpha);
  set_arg(kh, kGMuCosAlpha, g_mu_cos_alpha);
  set_arg(kh, kKDrag, static_cast<Real>(options.skier.k_per_m));
  set_arg(kh, kCarry, static_cast<Real>(options.skier.carry));
  set_arg(kh, kUpper, static_cast<Real>(options.penalty.upper));
  set_arg(kh, kLower, static_cast<Real>(options.penalty.lower));
  set_arg(kh, kPowerInt, power_int);
  set_arg(kh, kPower, static_cast<Real>(p));

  // Host memory the non-blocking reads write into lives longer than `drain`.
  const std::size_t last = edge_rows - 1;
  const int n_from = lay.n[last], n_end = lay.n[last + 1], end_stride = lay.stride[last + 1];
  const std::size_t n_last =
      static_cast<std::size_t>(n_from) * static_cast<std::size_t>(end_stride);
  std::vector<Real> t_last(n_last);
  cl_command_queue q = rt.queue();
  QueueDrain drain(q);
  std::size_t chunk_first = 0;  // first edge row held in the device ring
  for (std::size_t e = 0; e < edge_rows; ++e) {
    const int r = static_cast<int>(e);
    const cl_int n_prev = e == 0 ? 0 : lay.n[e - 1], n_cur = lay.n[e], n_next = lay.n[e + 1];
    const cl_int off_cur = lay.x_offset[e], off_next = lay.x_offset[e + 1];
    const cl_int stride_cur = lay.stride[e], stride_next = lay.stride[e + 1];
    const Real y_cur = static_cast<Real>(mesh.rows[e].y_m),
               y_next = static_cast<Real>(mesh.rows[e + 1].y_m);
    const std::size_t slot = e - chunk_first;
    const cl_int back_off = static_cast<cl_int>(slot * cells);
    const cl_int sims_off = static_cast<cl_int>(e * lay.max_nodes);
    const cl_int first_row = e == 0 ? 1 : 0;
    set_arg(kh, kOffCur, off_cur);
    set_arg(kh, kOffNext, off_next);
    set_arg(kh, kNPrev, n_prev);
    set_arg(kh, kNCur, n_cur);
    set_arg(kh, kNNext, n_next);
    set_arg(kh, kStrideCur, stride_cur);
    set_arg(kh, kStrideNext, stride_next);
    set_arg(kh, kYCur, y_cur);
    set_arg(kh, kYNext, y_next);
    for (cl_uint b = 0; b < 4; ++b) {
      cl_mem in = values[(e + 1) % 2][b].get(), out = values[e % 2][b].get();
      set_arg(kh, kValuesIn + b, in);
      set_arg(kh, kValuesOut + b, out);
    }
    set_arg(kh, kBackOff, back_off);
    set_arg(kh, kSimsOff, sims_off);
    set_arg(kh, kFirstRow, first_row);
    // Work item = VW edges (i, j0..j0+VW-1). On a CPU the work group is fixed at (1, kCpuGroup)
    // with the i range padded: PoCL compiles one work-group function per local size, so a
    // driver-chosen shape would cost an LLVM compile (about a second) for every new mesh size.
    // Elsewhere the driver picks the shape.
    const std::size_t n_i = static_cast<std::size_t>(n_cur);
    const std::size_t global[2] = {static_cast<std::size_t>(stride_next / vw),
                                   cpu ? (n_i + kCpuGroup - 1) / kCpuGroup * kCpuGroup : n_i};
    const std::size_t local[2] = {1, kCpuGroup};
    OPTILINE_CL_CHECK(clEnqueueNDRangeKernel(q, kh, 2, nullptr, global, cpu ? local : nullptr, 0,
                                             nullptr, nullptr));
    const bool ring_full = slot + 1 == lay.chunk_rows;
    if (ring_full || e + 1 == edge_rows) {
      OPTILINE_CL_CHECK(
          clEnqueueReadBuffer(q, back_mem, CL_FALSE, 0, (slot + 1) * cells * sizeof(cl_int),
                              back.data() + chunk_first * cells, 0, nullptr, nullptr));
      chunk_first = e + 1;
    }
    if (options.progress) {
      OPTILINE_CL_CHECK(clFinish(q));
      options.progress(r + 1, static_cast<int>(edge_rows));
    }
  }
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, values[last % 2][0].get(), CL_FALSE, 0,
                                        n_last * sizeof(Real), t_last.data(), 0, nullptr, nullptr));
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, sims_mem, CL_FALSE, 0,
                                        sims_host.size() * sizeof(cl_uint), sims_host.data(), 0,
                                        nullptr, nullptr));
  OPTILINE_CL_CHECK(clFinish(q));

  std::int64_t simulations = 0;
  for (cl_uint sims : sims_host) simulations += sims;
  // Answer: least T over the last row's edges, i then j ascending, strict less (dp.hpp).
  Real best_t = std::numeric_limits<Real>::infinity();
  int bi = -1, bj = -1;
  for (int i = 0; i < n_from; ++i) {
    for (int j = 0; j < n_end; ++j) {
      const Real t = t_last[static_cast<std::size_t>(i) * end_stride + j];
      if (t < best_t) {
        best_t = t;
        bi = i;
        bj = j;
      }
    }
  }
  DpSolution none;
  none.simulations = simulations;
  if (bi < 0) return none;

  std::vector<int> nodes(static_cast<std::size_t>(rows), 0);
  nodes[last + 1] = bj;
  nodes[last] = bi;
  for (std::size_t e = last; e >= 1; --e) {
    const int from = nodes[e], to = nodes[e + 1];
    const int k = back[e * cells + static_cast<std::size_t>(from) * lay.stride[e + 1] +
                       static_cast<std::size_t>(to)];
    if (k < 0 || k >= lay.n[e - 1])
      throw core::DeviceError("OpenCL DP: broken back-pointer chain at row " + std::to_string(e));
    nodes[e - 1] = k;
  }
  // Per-node times and speeds from the re-simulation oracle (the same closed form on the host,
  // in double). In double precision the total is the device's own sum, which the parity tests
  // compare with the serial one; the float kernel's line is re-timed exactly by this pass.
  DpSolution sol = simulate_line(mesh, options, nodes);
  if (!sol.feasible) {
    if (kFloat) return none;  // float rounding let an edge on the margin of a stop through
    throw core::DeviceError("OpenCL DP: the chosen line does not re-simulate as feasible");
  }
  if (!kFloat) sol.time_s = static_cast<double>(best_t);
  sol.simulations = simulations;
  return sol;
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
    // It runs serially, and says so once.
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
  if (mesh.row_count() < 2) throw core::InputError("", "the mesh needs at least two rows");
  if (cl_options.vector_width != 0 && cl_options.vector_width != 1 &&
      cl_options.vector_width != 2 && cl_options.vector_width != 4 &&
      cl_options.vector_width != 8 && cl_options.vector_width != 16)
    throw core::InputError("--cl-vector-width", "must be 0 (auto), 1, 2, 4, 8 or 16, got " +
                                                    std::to_string(cl_options.vector_width));

  if (cl_options.precision == "float") return run_dp<float>(mesh, options, cl_options, info);
  if (cl_options.precision != "double" && !cl_options.precision.empty())
    throw core::InputError("--cl-precision",
                           "expected double or float, got \"" + cl_options.precision + "\"");
  return run_dp<double>(mesh, options, cl_options, info);
}

}  // namespace optiline::ski
