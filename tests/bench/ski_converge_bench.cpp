// Convergence benchmark of the ski engine (issue 10): per embedded example, the default solve
// (coarse mesh, band refinement, polish) against a tight tolerance and against one full fine
// mesh on the same rows: time, segment simulations, wall and CPU seconds; serial and OpenCL;
// and what exact mode on the coarse pass adds after refinement and polish. Prints figures;
// never a pass/fail test.
//
//   bench_ski_converge [fine_columns] [--turn-model penalty|radius] [--no-fine] [course ...]
//   (default 256 fine columns, eq. 29, every embedded course; --no-fine skips the fine mesh,
//   which costs most of the run on the drag courses)

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "core/errors.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"

using namespace optiline::ski;
namespace model = optiline::model;
using optiline::bench::process_cpu_s;
using optiline::bench::wall_s;

namespace {

struct Run {
  double time_s = 0, ne_s = 0, wall = 0, cpu = 0;
  long long sims = 0;
  bool converged = false;
  std::string used;
  bool ok = false;
};

Run run(const Course& c, SolveOptions o) {
  o.progress = false;
  Run r;
  const double w0 = wall_s(), c0 = process_cpu_s();
  try {
    const auto res = solve_course(c, o);
    r.wall = wall_s() - w0;
    r.cpu = process_cpu_s() - c0;
    r.ok = res.time_s.has_value();
    r.time_s = res.time_s.value_or(0);
    r.ne_s = res.no_elimination.time_s.value_or(0);
    r.sims = res.simulations;
    r.converged = res.refinement.converged;
    r.used = model::json_name(res.backend.used);
  } catch (const std::exception& e) {
    std::printf("  (%s)\n", e.what());
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int fine = 256;
  bool run_fine = true;
  std::optional<TurnModelKind> turn;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--turn-model" && i + 1 < argc) {
      turn = optiline::model::from_json_name<TurnModelKind>(argv[++i]);
      if (!turn) {
        std::fprintf(stderr, "--turn-model: expected penalty, radius or carve\n");
        return 2;
      }
    } else if (a == "--no-fine") {
      run_fine = false;
    } else if (i == 1 && std::atoi(argv[i]) > 0) {
      fine = std::atoi(argv[i]);
    } else {
      names.push_back(a.size() > 5 && a.substr(a.size() - 5) == ".json" ? a : a + ".json");
    }
  }
  if (names.empty()) names = embedded_course_names();
  std::printf(
      "default = course mesh + band refinement (tol 1e-4) + polish; tight = tol 1e-9, 40 passes;"
      "\nfine = one %d-column mesh on the same rows, no refinement (the paper's method)\n\n",
      fine);
  std::printf("%-26s %10s %10s %8s %9s %7s %7s | %10s %7s | %10s %9s %7s | %10s %7s %7s | %10s\n",
              "course", "default s", "tight s", "diff %", "sims M", "wall s", "cpu s", "x-only s",
              "cpu s", "fine s", "sims M", "wall s", "opencl s", "wall s", "cpu s", "exact s");
  for (const std::string& name : names) {
    const Course c = load_course("embedded:" + name);
    SolveOptions d;
    d.backend = model::Backend::kSerial;
    d.turn_model = turn;
    const Run def = run(c, d);
    SolveOptions xo = d;
    xo.refine.polish_rows = false;
    const Run xonly = run(c, xo);
    SolveOptions t = d;
    t.refine.tolerance = 1e-9;
    t.refine.max_passes = 40;
    const Run tight = run(c, t);
    SolveOptions f = d;
    f.columns = fine;
    f.refine.enabled = false;
    f.refine.polish = false;
    const Run full = run_fine ? run(c, f) : Run{};
    SolveOptions cl = d;
    cl.backend = model::Backend::kOpenCl;
    (void)run(c, cl);  // first use builds the program; the figures are from the second run
    const Run dev = run(c, cl);
    SolveOptions ex = d;
    ex.exact = true;
    const Run exact = run(c, ex);
    const double diff = tight.ok ? 100 * (def.time_s / tight.time_s - 1) : 0;
    std::printf(
        "%-26s %10.5f %10.5f %+8.4f %9.2f %7.2f %7.2f | %10.5f %7.2f | %10.5f %9.1f %7.2f | %10.5f "
        "%7.2f %7.2f | %10.5f\n",
        name.substr(0, name.size() - 5).c_str(), def.time_s, tight.time_s, diff, def.sims / 1e6,
        def.wall, def.cpu, xonly.time_s, xonly.cpu, full.time_s, full.sims / 1e6, full.wall,
        dev.used == "opencl" ? dev.time_s : 0.0, dev.wall, dev.cpu, exact.ok ? exact.time_s : 0.0);
    std::fflush(stdout);
  }
  return 0;
}
