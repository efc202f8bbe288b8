// Benchmark of the ski DP backends, mirroring the paper's Tables 1 and 2 (R. Debski, AMCS 24(3),
// 2014): the unsymmetric course without and with friction (mu = 0.12, k = 0.05) at 8 to 256
// columns, serial (one core) against OpenCL (PoCL: all cores, vectorised), wall time and
// simulations per second, and whether both chose the same line. Then the segment simulation's
// cost in isolation (ns per evaluation, host scalar and device vectorised) against the DP's
// achieved rate, to say how far the DP is from the machine's limit.
//
// Usage: bench_ski_opencl [--columns 8,16,...] [--serial-max C] [--repeat N] [--vw VW]
//                         [course ...]
// Courses default to embedded:gs-unsymmetric.json and embedded:gs-unsymmetric-friction.json.
// A program that prints figures, never a test.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "cl/check.hpp"
#include "cl/handles.hpp"
#include "cl/kernel_source.hpp"
#include "cl/runtime.hpp"
#include "ski/closed_form.hpp"
#include "ski/course.hpp"
#include "ski/dp.hpp"
#include "ski/dp_opencl.hpp"
#include "ski/mesh.hpp"

namespace {

using namespace optiline;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** CPU seconds (user + system) of the whole process, PoCL's worker threads included. */
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stoi(item));
  return out;
}

struct Timed {
  ski::DpSolution sol;
  double best_s = 0;
  double cpu_s = 1e300;  // CPU seconds of the run with the best wall time
};

template <typename F>
void timed_run(Timed& t, F&& run) {
  const double c0 = cpu_seconds();
  const auto t0 = Clock::now();
  t.sol = run();
  const double wall = seconds_since(t0);
  if (wall < t.best_s) {
    t.best_s = wall;
    t.cpu_s = cpu_seconds() - c0;
  }
}

void bench_course(const std::string& spec, const std::vector<int>& columns, int serial_max,
                  int repeat, const ski::OpenClOptions& clo) {
  const ski::Course course = ski::load_course(spec);
  std::printf("\n### %s (%s): mu = %g, k = %g 1/m, rows_between = %d\n\n", course.name.c_str(),
              spec.c_str(), course.skier.mu, course.skier.k_per_m, course.rows_between);
  std::printf(
      "| columns | rows | simulations | line time (s) | serial (s) | serial Msim/s |"
      " OpenCL (s) | OpenCL Msim/s | speed-up (CPU-time) | same line | OpenCL 1st call (s) |"
      " float (s) | float Msim/s | float line vs double |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|---:|---:|---:|---:|\n");
  for (int c : columns) {
    const ski::Mesh mesh = ski::build_mesh(course, c, course.rows_between);
    ski::DpOptions o;
    o.slope_deg = course.slope_deg;
    o.skier = course.skier;
    o.penalty = course.penalty;
    model::BackendInfo info;
    // Warm-up builds (or fetches) the program; the timed runs exclude compilation.
    const auto w0 = Clock::now();
    ski::solve_dp_opencl(mesh, o, clo, info);
    const double first_s = seconds_since(w0);
    // Serial and OpenCL runs alternate, best of `repeat` each, so that both see the same
    // machine load (this 2-core machine is shared).
    const bool run_serial = c <= serial_max;
    const int reps = c >= 128 ? std::max(1, repeat - 1) : repeat;
    ski::OpenClOptions clf = clo;
    clf.precision = model::KernelPrecision::kFloat;
    ski::solve_dp_opencl(mesh, o, clf, info);  // warm-up of the float program
    Timed cl, se, fl;
    cl.best_s = se.best_s = fl.best_s = 1e300;
    for (int r = 0; r < reps; ++r) {
      timed_run(cl, [&] { return ski::solve_dp_opencl(mesh, o, clo, info); });
      timed_run(fl, [&] { return ski::solve_dp_opencl(mesh, o, clf, info); });
      if (run_serial) timed_run(se, [&] { return ski::solve_dp_serial(mesh, o); });
    }
    const double sims = static_cast<double>(cl.sol.simulations);
    char serial_s[32] = "-", serial_rate[32] = "-", speedup[48] = "-", same[8] = "-";
    if (run_serial) {
      std::snprintf(serial_s, sizeof serial_s, "%.4f", se.best_s);
      std::snprintf(serial_rate, sizeof serial_rate, "%.1f",
                    static_cast<double>(se.sol.simulations) / se.best_s / 1e6);
      // Wall-time ratio, and in brackets the ratio of serial CPU time to half the OpenCL CPU
      // time: what two idle cores give, whatever else loads this shared machine.
      std::snprintf(speedup, sizeof speedup, "%.2fx (%.2fx)", se.best_s / cl.best_s,
                    se.cpu_s / (cl.cpu_s / 2));
      const bool eq = se.sol.nodes == cl.sol.nodes &&
                      std::fabs(se.sol.time_s - cl.sol.time_s) <= 1e-9 * se.sol.time_s;
      std::snprintf(same, sizeof same, "%s", eq ? "yes" : "NO");
    }
    char float_err[32] = "-";
    if (fl.sol.feasible && cl.sol.feasible)
      std::snprintf(float_err, sizeof float_err, "%.1e",
                    (fl.sol.time_s - cl.sol.time_s) / cl.sol.time_s);
    char line_time[32] = "none";
    if (cl.sol.feasible) std::snprintf(line_time, sizeof line_time, "%.4f", cl.sol.time_s);
    std::printf(
        "| %d | %d | %.0f | %s | %s | %s | %.4f | %.1f | %s | %s | %.3f | %.4f | %.1f | %s |\n", c,
        mesh.row_count(), sims, line_time, serial_s, serial_rate, cl.best_s, sims / cl.best_s / 1e6,
        speedup, same, first_s, fl.best_s,
        static_cast<double>(fl.sol.simulations) / fl.best_s / 1e6, float_err);
    std::fflush(stdout);
  }
}

/** Host: the serial engine's inlined closed form on one core, ns per evaluation. */
double host_ns_per_eval(double l, double a, double k, double dv) {
  const int segments = 64, per = 1 << 16;
  double acc = 0;
  const auto t0 = Clock::now();
  for (int s = 0; s < segments; ++s) {
    const ski::ClosedSegment cs = ski::ClosedSegment::make(l + 1e-3 * s, a, k);
    for (int m = 0; m < per; ++m) {
      const ski::SegmentResult r = ski::closed_evaluate(cs, dv * (m & 255) + 1e-3 * (m & 7));
      acc += r.t_s + r.v1_mps;
    }
  }
  const double dt = seconds_since(t0);
  if (acc == 42) std::printf(" ");  // keeps the loop alive
  return dt * 1e9 / (static_cast<double>(segments) * per);
}

/** Device: the kernel's segment function over many work items, ns per evaluation. */
double device_ns_per_eval(cl::Runtime& rt, double l, double a, double k, double dv) {
  const int vw = rt.device().kind == cl::DeviceKind::kCpu
                     ? static_cast<int>(rt.device().double_vector_width)
                     : 1;
  const std::vector<cl::Define> defs = {{"VW", std::to_string(vw)},
                                        {"SKI_DRAG", k > 0 ? "1" : "0"}};
  cl_program program =
      rt.program(cl::assemble_source(defs, cl::load_kernel("ski_dp.cl")), "-cl-std=CL1.2");
  cl::Kernel kernel(
      OPTILINE_CL_CHECK_ERR(err, clCreateKernel(program, "ski_segment_throughput", &err)));
  const std::size_t items = 1 << 14;
  const cl_int per = 1 << 10;
  cl::Buffer out(OPTILINE_CL_CHECK_ERR(
      err, clCreateBuffer(rt.context(), CL_MEM_WRITE_ONLY, items * sizeof(double), nullptr, &err)));
  cl_mem out_mem = out.get();
  OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), 0, sizeof per, &per));
  OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), 1, sizeof l, &l));
  OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), 2, sizeof a, &a));
  OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), 3, sizeof k, &k));
  OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), 4, sizeof dv, &dv));
  OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), 5, sizeof out_mem, &out_mem));
  double best = 1e300;
  for (int r = 0; r < 4; ++r) {
    const auto t0 = Clock::now();
    const std::size_t work_items = items / static_cast<std::size_t>(vw);
    OPTILINE_CL_CHECK(clEnqueueNDRangeKernel(rt.queue(), kernel.get(), 1, nullptr, &work_items,
                                             nullptr, 0, nullptr, nullptr));
    OPTILINE_CL_CHECK(clFinish(rt.queue()));
    if (r > 0) best = std::min(best, seconds_since(t0));  // r = 0 warms up
  }
  return best * 1e9 / (static_cast<double>(items) * per);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> columns = {8, 16, 32, 64, 96, 128, 256};
  int serial_max = 256, repeat = 3;
  ski::OpenClOptions clo;
  std::vector<std::string> courses;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--columns" && i + 1 < argc) {
      columns = parse_list(argv[++i]);
    } else if (a == "--serial-max" && i + 1 < argc) {
      serial_max = std::atoi(argv[++i]);
    } else if (a == "--vw" && i + 1 < argc) {
      clo.vector_width = std::atoi(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: bench_ski_opencl [--columns 8,16,...] [--serial-max C] [--repeat N] "
          "[course ...]\n");
      return 0;
    } else {
      courses.push_back(a);
    }
  }
  if (courses.empty())
    courses = {"embedded:gs-unsymmetric.json", "embedded:gs-unsymmetric-friction.json"};
  try {
    cl::Runtime& rt = cl::Runtime::shared(cl::DeviceRequirements{true, ""});
    std::printf("OpenCL device: %s / %s (%s, %u compute units, driver %s)\n",
                rt.device().platform_name.c_str(), rt.device().name.c_str(),
                cl::device_kind_name(rt.device().kind), rt.device().compute_units,
                rt.device().driver_version.c_str());
    for (const auto& c : courses) bench_course(c, columns, serial_max, repeat, clo);

    // Segments like the DP's (rows about 2.7 m apart, beta about 25 deg), entry speeds over the
    // range the DP sees: 0-12.75 m/s frictionless, 0-5.1 m/s (around terminal speed) with drag.
    std::printf("\n### Segment simulation in isolation (3 m segment, cos(beta) = 0.9)\n\n");
    std::printf(
        "| model | entry speeds (m/s) | host, 1 core (ns/eval) | device, all cores "
        "(ns/eval) |\n|---|---|---:|---:|\n");
    const double alpha = 15 * M_PI / 180;
    const double a_free = 9.81 * std::sin(alpha) * 0.9;
    const double a_fric = 9.81 * (std::sin(alpha) * 0.9 - 0.12 * std::cos(alpha));
    std::printf("| mu = k = 0 | 0-12.75 | %.2f | %.2f |\n", host_ns_per_eval(3, a_free, 0, 0.05),
                device_ns_per_eval(rt, 3, a_free, 0, 0.05));
    std::printf("| mu = 0.12, k = 0.05 | 0-5.1 | %.2f | %.2f |\n",
                host_ns_per_eval(3, a_fric, 0.05, 0.02),
                device_ns_per_eval(rt, 3, a_fric, 0.05, 0.02));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ski_opencl: %s\n", e.what());
    return 3;
  }
  return 0;
}
