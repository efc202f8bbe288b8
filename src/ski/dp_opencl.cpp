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
#include "ski/skier_physics.hpp"
#include "ski/solve_option.hpp"
#include "ski/surface.hpp"
#include "ski/trace_back.hpp"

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
                 std::size_t real_bytes, bool terrain) {
  std::uint64_t max_alloc = dev.max_alloc_bytes;
  std::uint64_t global = dev.global_mem_bytes;
  if (cap_bytes > 0) {
    max_alloc = std::min(max_alloc, cap_bytes);
    global = std::min(global, cap_bytes);
  }
  const std::uint64_t value_bytes = lay.cells * real_bytes;
  // Two rows (ping-pong) of four values: T, carry * V, and the unit direction.
  // A terrain course adds the ground (four values per node), uz per side and the sub-chords.
  const std::uint64_t largest = terrain ? kSubChords * value_bytes : value_bytes;
  const std::uint64_t fixed = (terrain ? 10 + 2 * kSubChords : 8) * value_bytes +
                              (terrain ? 5 : 1) * lay.x_size * real_bytes +
                              static_cast<std::uint64_t>(rows) * lay.max_nodes * sizeof(cl_uint);
  const std::uint64_t row_back = lay.cells * sizeof(cl_int);
  if (largest > max_alloc || fixed + row_back > global)
    throw core::DeviceError("mesh too big for the OpenCL device: one row of " +
                            std::to_string(lay.cells) + " edges needs " + mib(largest) +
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

/** A built program on the chosen device, and what the result records about it. */
struct DeviceSetup {
  cl::Runtime* rt = nullptr;
  int vw = 1;
  bool cpu = false;
  cl_program program = nullptr;
};

/** The result's name for an OpenCL device type. */
model::DeviceType device_type(cl::DeviceKind kind) {
  switch (kind) {
    case cl::DeviceKind::kGpu:
      return model::DeviceType::kGpu;
    case cl::DeviceKind::kAccelerator:
      return model::DeviceType::kAccelerator;
    case cl::DeviceKind::kCpu:
      return model::DeviceType::kCpu;
    case cl::DeviceKind::kOther:
      break;
  }
  return model::DeviceType::kOther;
}

/** Picks the device, builds (or reuses) the program for precision Real and fills `info`. */
template <typename Real>
DeviceSetup set_up_device(const DpOptions& options, const OpenClOptions& cl_options,
                          model::BackendInfo& info) {
  constexpr bool kFloat = std::is_same_v<Real, float>;
  DeviceSetup d;
  d.rt = &cl::Runtime::shared(cl::DeviceRequirements{!kFloat, cl_options.device_filter});
  const cl::DeviceDescription& dev = d.rt->device();
  d.vw = pick_vector_width(dev, cl_options.vector_width, kFloat);
  d.cpu = dev.kind == cl::DeviceKind::kCpu;
  const bool drag = options.skier.k_per_m > 0;
  const std::vector<cl::Define> defines = {{"VW", std::to_string(d.vw)},
                                           {"SKI_DRAG", drag ? "1" : "0"},
                                           {"SKI_FLOAT", kFloat ? "1" : "0"},
                                           {"SKI_SUB_CHORDS", std::to_string(kSubChords)}};
  const auto source = cl::load_kernel("ski_dp.cl");
  d.program = d.rt->program(cl::assemble_source(defines, source), kBuildOptions);
  info.used = model::Backend::kOpenCl;
  info.platform = dev.platform_name;
  info.device = dev.name;
  info.device_type = device_type(dev.kind);
  info.driver_version = dev.driver_version;
  info.build_options = std::string(kBuildOptions) + " -DVW=" + std::to_string(d.vw) +
                       " -DSKI_DRAG=" + (drag ? "1" : "0") +
                       " -DSKI_FLOAT=" + (kFloat ? "1" : "0") +
                       (options.surface ? " -DSKI_SUB_CHORDS=" + std::to_string(kSubChords) : "") +
                       " (" + source.name + " " + source.hash.substr(0, 19) + ")";
  info.precision = kFloat ? model::KernelPrecision::kFloat : model::KernelPrecision::kDouble;
  return d;
}

/** The arguments of ski_dp_row (kernels/ski_dp.cl), in kernel order. The physics comes from
 *  SkierPhysics, the serial engine's own constants, converted to the kernel's precision. */
template <typename Real>
struct KernelArgs {
  // Set once per solve.
  cl_mem x = nullptr;
  cl_mem back = nullptr;
  cl_mem sims = nullptr;
  cl_int no_elimination = 0;
  Real g_sin_alpha = 0, g_mu_cos_alpha = 0, k_drag = 0, carry = 1;
  Real upper = 0, lower = 0;
  cl_int power_int = -1;
  Real power = 0;
  cl_int turn_model = 0;  // 0: eq. 29, 1: the radius rule, 2: the carve rule (turn_model.hpp)
  Real radius_q = 0, a_carved = 0, a_skid = 0;
  Real carve_k_ski = 0, carve_a_lat = 0, carve_mu = 0, carve_g_cos = 0, carve_skid_mu = 0;
  // Set per row.
  cl_int off_cur = 0, off_next = 0, n_prev = 0, n_cur = 0, n_next = 0, off_prev = 0;
  cl_int stride_cur = 0, stride_next = 0;
  Real y_cur = 0, y_next = 0, y_prev = 0;
  cl_mem values_in[4] = {}, values_out[4] = {};  // T, carry * V, ux, uy
  cl_int back_off = 0, sims_off = 0, first_row = 0;
  // A terrain course (src/ski/README.md §Terrain): the ground at the nodes, the edges' uz.
  cl_int terrain = 0;
  cl_mem z = nullptr, nx = nullptr, ny = nullptr, nz = nullptr;
  cl_mem uz_in = nullptr, uz_out = nullptr;
  Real g = 0, mu = 0;
  cl_mem sub_l = nullptr, sub_a = nullptr;  // the row's sub-chords (write_sub_chords)

  static KernelArgs make(const DpOptions& options) {
    const SkierPhysics ph = SkierPhysics::make(options.slope_deg, options.skier);
    KernelArgs a;
    a.no_elimination = options.no_elimination ? 1 : 0;
    a.g_sin_alpha = static_cast<Real>(ph.g_sin_alpha);
    a.g_mu_cos_alpha = static_cast<Real>(ph.g_mu_cos_alpha);
    a.k_drag = static_cast<Real>(ph.k_per_m);
    a.carry = static_cast<Real>(ph.carry);
    a.upper = static_cast<Real>(options.penalty.upper);
    a.lower = static_cast<Real>(options.penalty.lower);
    a.power_int = integer_power(options.penalty);
    a.power = static_cast<Real>(options.penalty.power);
    const RadiusRule rule = RadiusRule::make(options.turn, options.skier.g_mps2);
    a.turn_model = options.turn.kind == TurnModelKind::kRadius  ? 1
                   : options.turn.kind == TurnModelKind::kCarve ? 2
                                                                : 0;
    const CarveRule carve =
        CarveRule::make(options.turn, options.skier.mu, options.skier.g_mps2, options.slope_deg);
    a.carve_k_ski = static_cast<Real>(carve.k_ski);
    a.carve_a_lat = static_cast<Real>(carve.a_lat);
    a.carve_mu = static_cast<Real>(carve.mu);
    a.carve_g_cos = static_cast<Real>(carve.g_cos);
    a.carve_skid_mu = static_cast<Real>(carve.skid_mu);
    a.radius_q = static_cast<Real>(rule.q);
    a.a_carved = static_cast<Real>(rule.a_carved);
    a.a_skid = static_cast<Real>(rule.a_skid);
    a.terrain = options.surface ? 1 : 0;
    a.g = static_cast<Real>(options.skier.g_mps2);
    a.mu = static_cast<Real>(options.skier.mu);
    return a;
  }

  /** Sets every argument on `kernel` (cheap: clSetKernelArg copies a few bytes each). */
  void bind(cl_kernel kernel) const {
    cl_uint i = 0;
    set_arg(kernel, i++, x);
    for (cl_int v : {off_cur, off_next, n_prev, n_cur, n_next, stride_cur, stride_next})
      set_arg(kernel, i++, v);
    set_arg(kernel, i++, y_cur);
    set_arg(kernel, i++, y_next);
    for (cl_mem m : values_in) set_arg(kernel, i++, m);
    for (cl_mem m : values_out) set_arg(kernel, i++, m);
    set_arg(kernel, i++, back);
    set_arg(kernel, i++, back_off);
    set_arg(kernel, i++, sims);
    set_arg(kernel, i++, sims_off);
    set_arg(kernel, i++, first_row);
    set_arg(kernel, i++, no_elimination);
    for (Real v : {g_sin_alpha, g_mu_cos_alpha, k_drag, carry, upper, lower})
      set_arg(kernel, i++, v);
    set_arg(kernel, i++, power_int);
    set_arg(kernel, i++, power);
    set_arg(kernel, i++, turn_model);
    set_arg(kernel, i++, off_prev);
    set_arg(kernel, i++, y_prev);
    for (Real v : {radius_q, a_carved, a_skid, carve_k_ski, carve_a_lat, carve_mu, carve_g_cos,
                   carve_skid_mu})
      set_arg(kernel, i++, v);
    set_arg(kernel, i++, terrain);
    for (cl_mem m : {z, nx, ny, nz, uz_in, uz_out}) set_arg(kernel, i++, m);
    set_arg(kernel, i++, g);
    set_arg(kernel, i++, mu);
    set_arg(kernel, i++, sub_l);
    set_arg(kernel, i++, sub_a);
  }
};

/** Device buffers of one solve. */
struct DpBuffers {
  cl::Buffer x;
  cl::Buffer values[2][4];  // [side][T, carry * V, ux, uy]; the side alternates per row
  cl::Buffer back;          // ring of chunk_rows back-pointer rows
  cl::Buffer sims;          // simulations per (edge row, node)
  cl::Buffer ground[4];     // terrain: z, nx, ny, nz per node (x's layout)
  cl::Buffer uz[2];         // terrain: the edges' uz, per side
  cl::Buffer sub[2];        // terrain: the row's sub-chords, length and acceleration
};

/** The ground at every node of a terrain course, x's layout (padding repeats a row's last). */
template <typename Real>
void make_ground_buffers(const cl::Runtime& rt, const Mesh& mesh, const Layout& lay,
                         const Surface& surface, DpBuffers& b) {
  std::vector<Real> g[4];
  for (auto& v : g) v.assign(lay.x_size, Real{0});
  for (int r = 0; r < mesh.row_count(); ++r) {
    const MeshRow& row = mesh.rows[static_cast<std::size_t>(r)];
    for (int q = 0; q < lay.stride[r]; ++q) {
      const SurfacePoint p =
          surface.at(row.x_m[static_cast<std::size_t>(std::min(q, lay.n[r] - 1))], row.y_m);
      const auto at = static_cast<std::size_t>(lay.x_offset[r] + q);
      g[0][at] = static_cast<Real>(p.z_m);
      g[1][at] = static_cast<Real>(p.nx);
      g[2][at] = static_cast<Real>(p.ny);
      g[3][at] = static_cast<Real>(p.nz);
    }
  }
  for (int c = 0; c < 4; ++c)
    b.ground[c] = make_buffer(rt, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                              g[c].size() * sizeof(Real), g[c].data());
  for (auto& u : b.uz) u = make_buffer(rt, CL_MEM_READ_WRITE, lay.cells * sizeof(Real));
  for (auto& u : b.sub)
    u = make_buffer(rt, CL_MEM_READ_ONLY, kSubChords * lay.cells * sizeof(Real));
}

/** Host copies of one row's sub-chords (write_sub_chords), kept alive across the row's write. */
template <typename Real>
struct SubChordRow {
  std::vector<Real> l, a;
};

/** Writes edge row e's sub-chords for the kernel: every edge (i, j), padding j repeating the
 *  row's last node, timed as the serial engine times it (surface_path on the same ground at the
 *  nodes); part p at [p * n(e) * stride(e + 1) + i * stride(e + 1) + j], length 0 for an edge on
 *  its chord alone. The write is blocking, so the host computes the next row while the device
 *  runs this one. */
template <typename Real>
void write_sub_chords(cl_command_queue q, const Mesh& mesh, const Layout& lay,
                      const DpOptions& options, std::size_t e, const DpBuffers& buf,
                      SubChordRow<Real>& host) {
  const Surface& ground = *options.surface;
  const MeshRow& a = mesh.rows[e];
  const MeshRow& b = mesh.rows[e + 1];
  const int n_cur = lay.n[e], n_next = lay.n[e + 1], stride = lay.stride[e + 1];
  const std::size_t row_cells = static_cast<std::size_t>(n_cur) * static_cast<std::size_t>(stride);
  host.l.assign(kSubChords * row_cells, Real{0});
  host.a.assign(kSubChords * row_cells, Real{0});
  std::vector<SurfacePoint> to;
  for (int j = 0; j < n_next; ++j)
    to.push_back(ground.at(b.x_m[static_cast<std::size_t>(j)], b.y_m));
  for (int i = 0; i < n_cur; ++i) {
    const double xi = a.x_m[static_cast<std::size_t>(i)];
    const SurfacePoint from = ground.at(xi, a.y_m);
    for (int j = 0; j < stride; ++j) {
      const auto jn = static_cast<std::size_t>(std::min(j, n_next - 1));
      if (!surface_bends(ground, from.z_m, to[jn].z_m, xi, a.y_m, b.x_m[jn], b.y_m)) continue;
      const SurfacePath path = surface_path(ground, from, to[jn], xi, a.y_m, b.x_m[jn], b.y_m,
                                            options.skier.g_mps2, options.skier.mu);
      const std::size_t o = static_cast<std::size_t>(i) * stride + static_cast<std::size_t>(j);
      for (std::size_t p = 0; p < kSubChords; ++p) {
        host.l[p * row_cells + o] = static_cast<Real>(path.l_m[p]);
        host.a[p * row_cells + o] = static_cast<Real>(path.a_mps2[p]);
      }
    }
  }
  OPTILINE_CL_CHECK(clEnqueueWriteBuffer(q, buf.sub[0].get(), CL_TRUE, 0,
                                         host.l.size() * sizeof(Real), host.l.data(), 0, nullptr,
                                         nullptr));
  OPTILINE_CL_CHECK(clEnqueueWriteBuffer(q, buf.sub[1].get(), CL_TRUE, 0,
                                         host.a.size() * sizeof(Real), host.a.data(), 0, nullptr,
                                         nullptr));
}

template <typename Real>
DpBuffers make_buffers(const cl::Runtime& rt, const Mesh& mesh, const Layout& lay) {
  // Node x of every row, each row padded to its stride by repeating its last node.
  std::vector<Real> xs(lay.x_size, Real{0});
  for (int r = 0; r < mesh.row_count(); ++r) {
    const auto& row = mesh.rows[static_cast<std::size_t>(r)].x_m;
    for (int q = 0; q < lay.stride[r]; ++q)
      xs[static_cast<std::size_t>(lay.x_offset[r] + q)] =
          static_cast<Real>(row[static_cast<std::size_t>(std::min(q, lay.n[r] - 1))]);
  }
  DpBuffers b;
  b.x =
      make_buffer(rt, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, xs.size() * sizeof(Real), xs.data());
  for (auto& side : b.values)
    for (auto& v : side) v = make_buffer(rt, CL_MEM_READ_WRITE, lay.cells * sizeof(Real));
  b.back = make_buffer(rt, CL_MEM_WRITE_ONLY, lay.chunk_rows * lay.cells * sizeof(cl_int));
  std::vector<cl_uint> zeros(static_cast<std::size_t>(mesh.row_count() - 1) * lay.max_nodes, 0);
  b.sims = make_buffer(rt, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, zeros.size() * sizeof(cl_uint),
                       zeros.data());
  return b;
}

/** Sets the per-row arguments of edge row e and enqueues its launch. Work item = VW edges
 *  (i, j0..j0+VW-1). On a CPU the work group is fixed at (1, kCpuGroup) with the i range
 *  padded: PoCL compiles one work-group function per local size, so a driver-chosen shape would
 *  cost an LLVM compile (about a second) for every new mesh size. Elsewhere the driver picks. */
template <typename Real>
void launch_row(cl_command_queue q, cl_kernel kernel, KernelArgs<Real>& args, const Mesh& mesh,
                const Layout& lay, const DpBuffers& buf, std::size_t e, std::size_t slot,
                bool cpu) {
  args.n_prev = e == 0 ? 0 : lay.n[e - 1];
  args.n_cur = lay.n[e];
  args.n_next = lay.n[e + 1];
  args.off_cur = lay.x_offset[e];
  args.off_next = lay.x_offset[e + 1];
  args.stride_cur = lay.stride[e];
  args.stride_next = lay.stride[e + 1];
  args.y_cur = static_cast<Real>(mesh.rows[e].y_m);
  args.y_next = static_cast<Real>(mesh.rows[e + 1].y_m);
  args.off_prev = e == 0 ? 0 : lay.x_offset[e - 1];
  args.y_prev = static_cast<Real>(e == 0 ? 0.0 : mesh.rows[e - 1].y_m);
  for (std::size_t v = 0; v < 4; ++v) {
    args.values_in[v] = buf.values[(e + 1) % 2][v].get();
    args.values_out[v] = buf.values[e % 2][v].get();
  }
  args.back_off = static_cast<cl_int>(slot * lay.cells);
  args.sims_off = static_cast<cl_int>(e * lay.max_nodes);
  args.first_row = e == 0 ? 1 : 0;
  if (args.terrain) {
    args.uz_in = buf.uz[(e + 1) % 2].get();
    args.uz_out = buf.uz[e % 2].get();
  }
  args.bind(kernel);
  const std::size_t n_i = static_cast<std::size_t>(args.n_cur);
  const std::size_t global[2] = {static_cast<std::size_t>(args.stride_next / lay.vw),
                                 cpu ? (n_i + kCpuGroup - 1) / kCpuGroup * kCpuGroup : n_i};
  const std::size_t local[2] = {1, kCpuGroup};
  OPTILINE_CL_CHECK(clEnqueueNDRangeKernel(q, kernel, 2, nullptr, global, cpu ? local : nullptr, 0,
                                           nullptr, nullptr));
}

/** What the host reads back after the last launch. */
template <typename Real>
struct ReadBack {
  std::vector<cl_int> back;  // every edge row's back-pointers, edge row e at e * cells
  std::vector<Real> t_last;  // T of the last edge row, [i * stride + j]
  std::int64_t simulations = 0;
};

/** Runs every row on the device, streaming the back-pointer ring to the host as it fills. */
template <typename Real>
ReadBack<Real> run_rows(const DeviceSetup& d, const Mesh& mesh, const DpOptions& options,
                        Layout& lay) {
  const std::size_t edge_rows = static_cast<std::size_t>(mesh.row_count() - 1);
  const std::size_t cells = lay.cells;
  cl::Kernel kernel(OPTILINE_CL_CHECK_ERR(err, clCreateKernel(d.program, "ski_dp_row", &err)));
  DpBuffers buf = make_buffers<Real>(*d.rt, mesh, lay);
  KernelArgs<Real> args = KernelArgs<Real>::make(options);
  args.x = buf.x.get();
  if (options.surface) {
    make_ground_buffers<Real>(*d.rt, mesh, lay, *options.surface, buf);
    args.z = buf.ground[0].get();
    args.nx = buf.ground[1].get();
    args.ny = buf.ground[2].get();
    args.nz = buf.ground[3].get();
    args.sub_l = buf.sub[0].get();
    args.sub_a = buf.sub[1].get();
  } else {  // never read: any valid buffer
    args.z = args.nx = args.ny = args.nz = args.sub_l = args.sub_a = buf.x.get();
    args.uz_in = args.uz_out = buf.values[0][2].get();
  }
  args.back = buf.back.get();
  args.sims = buf.sims.get();

  // Host memory the non-blocking reads write into lives longer than `drain`.
  const std::size_t last = edge_rows - 1;
  ReadBack<Real> out;
  out.back.assign(edge_rows * cells, -1);
  out.t_last.resize(static_cast<std::size_t>(lay.n[last]) *
                    static_cast<std::size_t>(lay.stride[last + 1]));
  std::vector<cl_uint> sims(edge_rows * lay.max_nodes, 0);
  cl_command_queue q = d.rt->queue();
  QueueDrain drain(q);
  std::size_t chunk_first = 0;  // first edge row held in the device ring
  SubChordRow<Real> sub_row;
  for (std::size_t e = 0; e < edge_rows; ++e) {
    const std::size_t slot = e - chunk_first;
    if (options.surface) write_sub_chords<Real>(q, mesh, lay, options, e, buf, sub_row);
    launch_row(q, kernel.get(), args, mesh, lay, buf, e, slot, d.cpu);
    if (slot + 1 == lay.chunk_rows || e + 1 == edge_rows) {
      OPTILINE_CL_CHECK(
          clEnqueueReadBuffer(q, buf.back.get(), CL_FALSE, 0, (slot + 1) * cells * sizeof(cl_int),
                              out.back.data() + chunk_first * cells, 0, nullptr, nullptr));
      chunk_first = e + 1;
    }
    if (options.progress) {
      OPTILINE_CL_CHECK(clFinish(q));
      options.progress(static_cast<int>(e) + 1, static_cast<int>(edge_rows));
    }
  }
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, buf.values[last % 2][0].get(), CL_FALSE, 0,
                                        out.t_last.size() * sizeof(Real), out.t_last.data(), 0,
                                        nullptr, nullptr));
  OPTILINE_CL_CHECK(clEnqueueReadBuffer(q, buf.sims.get(), CL_FALSE, 0,
                                        sims.size() * sizeof(cl_uint), sims.data(), 0, nullptr,
                                        nullptr));
  OPTILINE_CL_CHECK(clFinish(q));
  for (cl_uint s : sims) out.simulations += s;
  return out;
}

/** The DP on the device in precision Real (double: exact parity; float: the named fast option,
 *  whose line is re-timed in double). */
template <typename Real>
DpSolution run_dp(const Mesh& mesh, const DpOptions& options, const OpenClOptions& cl_options,
                  model::BackendInfo& info) {
  constexpr bool kFloat = std::is_same_v<Real, float>;
  const int rows = mesh.row_count();
  const DeviceSetup d = set_up_device<Real>(options, cl_options, info);
  Layout lay = make_layout(mesh, d.vw);
  plan_memory(lay, rows, d.rt->device(), cl_options.max_device_bytes, sizeof(Real),
              options.surface != nullptr);
  const ReadBack<Real> rb = run_rows<Real>(d, mesh, options, lay);

  const std::size_t last_row = static_cast<std::size_t>(rows - 2);
  const int end_stride = lay.stride[last_row + 1];
  const BestLastEdge last = best_last_edge(lay.n[last_row], lay.n[last_row + 1], [&](int i, int j) {
    return rb.t_last[static_cast<std::size_t>(i) * end_stride + j];
  });
  DpSolution none;
  none.simulations = rb.simulations;
  if (last.i < 0) return none;
  const std::vector<int> nodes = trace_back(rows, last, [&](RowId e, ColumnId from, ColumnId to) {
    const std::size_t eu = e.at();
    const int k = rb.back[eu * lay.cells + from.at() * lay.stride[eu + 1] + to.at()];
    if (k < 0 || k >= lay.n[eu - 1])
      throw core::DeviceError("OpenCL DP: broken back-pointer chain at row " +
                              std::to_string(e.value()));
    return ColumnId(k);
  });
  // Per-node times and speeds from the re-simulation oracle (the same closed form on the host,
  // in double). In double precision the total is the device's own sum, which the parity tests
  // compare with the serial one; the float kernel's line is re-timed exactly by this pass.
  DpSolution sol = simulate_line(mesh, options, nodes);
  if (!sol.feasible) {
    if (kFloat) return none;  // float rounding let an edge on the margin of a stop through
    throw core::DeviceError("OpenCL DP: the chosen line does not re-simulate as feasible");
  }
  if (!kFloat) sol.time_s = last.t_s;
  sol.simulations = rb.simulations;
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
    info.used = model::Backend::kSerial;
    info.fallback_reason =
        "exact mode (Pareto labels per edge) runs serially: the label sets have no fixed size";
    return solve_dp_serial(mesh, options);
  }
  if (mesh.row_count() < 2) throw core::InputError("", "the mesh needs at least two rows");
  if (cl_options.vector_width != 0 && cl_options.vector_width != 1 &&
      cl_options.vector_width != 2 && cl_options.vector_width != 4 &&
      cl_options.vector_width != 8 && cl_options.vector_width != 16)
    throw OptionError(SolveOption::kClVectorWidth, "must be 0 (auto), 1, 2, 4, 8 or 16, got " +
                                                       std::to_string(cl_options.vector_width));

  if (cl_options.precision == model::KernelPrecision::kFloat)
    return run_dp<float>(mesh, options, cl_options, info);
  return run_dp<double>(mesh, options, cl_options, info);
}

}  // namespace optiline::ski
