// Ski DP benchmark: segment simulations per second and wall/CPU time of the serial DP on the
// unsymmetric giant-slalom examples at 8..256 columns (one core), and ns per isolated segment
// evaluation. Prints figures; never a pass/fail test.
//
//   bench_ski [max_columns] [course ...]     (default 256; gs-unsymmetric and -realistic)

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "ski/course.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/segment_model.hpp"

using namespace optiline::ski;
using optiline::bench::thread_cpu_s;
using optiline::bench::wall_s;

namespace {

DpOptions options_for(const Course& c) {
  DpOptions o;
  o.slope_deg = c.slope_deg;
  o.skier = c.skier;
  o.penalty = c.penalty;
  return o;
}

/** ns per evaluation of one segment for many entry speeds (the DP's inner operation). */
void isolated(const char* label, double a, double k) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 15);
  std::vector<double> v0(4096);
  for (double& v : v0) v = u(rng);
  const ClosedSegment cs = ClosedSegment::make(4.2, a, k);
  double sink = 0;
  const int reps = 2000;
  const double c0 = thread_cpu_s();
  for (int r = 0; r < reps; ++r) {
    for (double v : v0) sink += cs.evaluate(v).t_s;
  }
  const double c1 = thread_cpu_s();
  const int nreps = 4;
  for (int r = 0; r < nreps; ++r) {
    for (double v : v0) sink += simulate_numeric(4.2, a, k, v).t_s;
  }
  const double c2 = thread_cpu_s();
  std::printf("| %-28s | %8.1f | %10.0f |\n", label, 1e9 * (c1 - c0) / (reps * 4096.0),
              1e9 * (c2 - c1) / (nreps * 4096.0));
  if (sink == 42) std::printf(" ");
}

}  // namespace

int main(int argc, char** argv) {
  const int max_columns = argc > 1 ? std::atoi(argv[1]) : 256;
  std::vector<std::string> courses;
  for (int i = 2; i < argc; ++i) courses.push_back(argv[i]);
  if (courses.empty()) courses = {"embedded:gs-unsymmetric", "embedded:gs-unsymmetric-realistic"};

  std::printf(
      "Isolated segment evaluation (closed form: ClosedSegment::evaluate, constants hoisted)\n\n");
  std::printf("| case                         | closed ns | numeric ns |\n|---|---:|---:|\n");
  isolated("k = 0 (mu = k = 0)", 2.3, 0.0);
  isolated("k = 0.003, a > 0 (realistic)", 2.0, 0.003);
  isolated("k = 0.05, a > 0 (paper)", 1.2, 0.05);
  isolated("k = 0.05, a < 0 (traverse)", -0.8, 0.05);

  for (const std::string& name : courses) {
    const Course c = load_course(name);
    std::printf(
        "\n%s (mu = %g, k = %g, rows_between = %d), serial DP with the turn penalty, one core\n\n",
        c.name.c_str(), c.skier.mu, c.skier.k_per_m, c.rows_between);
    std::printf(
        "| columns | rows | simulations | wall s | CPU s | M sim/s (CPU) | ns/sim | time s |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (int cols = 8; cols <= max_columns; cols *= 2) {
      const Mesh m = build_mesh(c, cols, c.rows_between);
      const double w0 = wall_s(), c0 = thread_cpu_s();
      const DpSolution s = solve_dp_serial(m, options_for(c));
      const double c1 = thread_cpu_s(), w1 = wall_s();
      const double cpu = c1 - c0;
      std::printf("| %d | %d | %lld | %.3f | %.3f | %.1f | %.1f | %.3f |\n", cols, m.row_count(),
                  static_cast<long long>(s.simulations), w1 - w0, cpu,
                  static_cast<double>(s.simulations) / cpu / 1e6,
                  1e9 * cpu / static_cast<double>(s.simulations), s.feasible ? s.time_s : -1.0);
      std::fflush(stdout);
    }
  }
  return 0;
}
