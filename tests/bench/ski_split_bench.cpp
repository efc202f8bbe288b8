// Where a default solve's time goes (issue 22's speed target: a default converged solve of each
// embedded example in at most 0.3 s wall, serial, one core): per course the answer, whether it
// converged, the total wall and the wall of each step the result records (coarse DP, band DPs,
// the transfer onto the answer's rows, the polish with its re-timing, the finer-mesh check and
// the checks of any escalation).
// Prints figures; never a pass/fail test.
//
//   bench_ski_split [repeats] [course ...]   (default 3 repeats, the best wall of each kept;
//                                             every embedded course)

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"

using namespace optiline::ski;
namespace model = optiline::model;
using optiline::bench::thread_cpu_s;
using optiline::bench::wall_s;
using optiline::model::SkiPassKind;

namespace {

/** Wall seconds of one solve and of its steps. */
struct Split {
  double total = 0, cpu = 0, coarse = 0, band = 0, rows = 0, polish = 0, check = 0;
};

Split split_of(const optiline::model::SkiResult& r, double total) {
  Split s;
  s.total = total;
  for (const auto& p : r.refinement.passes) {
    const double w = p.compute_ms / 1e3;
    switch (p.kind) {
      case SkiPassKind::kCoarse:
        s.coarse += w;
        break;
      case SkiPassKind::kBand:
        s.band += w;
        break;
      case SkiPassKind::kRows:
        s.rows += w;
        break;
      case SkiPassKind::kPolish:
        s.polish += w;
        break;
    }
  }
  if (r.refinement.check) s.check = r.refinement.check->compute_ms / 1e3;
  // The checks an escalation went past are checks too (src/ski/README.md §Honest convergence).
  if (r.refinement.escalations)
    for (const auto& e : *r.refinement.escalations) s.check += e.compute_ms / 1e3;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i == 1 && std::atoi(argv[i]) > 0) {
      repeats = std::atoi(argv[i]);
    } else {
      names.push_back(a.size() > 5 && a.substr(a.size() - 5) == ".json" ? a : a + ".json");
    }
  }
  if (names.empty()) names = embedded_course_names();
  std::printf(
      "default solve, serial backend, best of %d by wall; cpu = the thread's CPU seconds, the "
      "steps'\n"
      "walls as the result records them (inflated alike when other processes share the core)\n",
      repeats);
  std::printf("%-26s %10s %5s | %7s %7s %7s %7s %7s %7s %7s %7s\n", "course", "time s", "conv",
              "cpu", "wall", "coarse", "band", "rows", "polish", "check", "other");
  double worst = 0;
  for (const std::string& name : names) {
    const Course c = load_course("embedded:" + name);
    SolveOptions o;
    o.backend = model::Backend::kSerial;
    o.progress = false;
    Split best;
    best.total = std::numeric_limits<double>::infinity();
    optiline::model::SkiResult res;
    for (int k = 0; k < repeats; ++k) {
      const double w0 = wall_s(), c0 = thread_cpu_s();
      res = solve_course(c, o);
      Split s = split_of(res, wall_s() - w0);
      s.cpu = thread_cpu_s() - c0;
      if (s.total < best.total) best = s;
    }
    worst = std::max(worst, best.cpu);
    const double other =
        best.total - best.coarse - best.band - best.rows - best.polish - best.check;
    std::printf("%-26s %10.5f %5s | %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f\n",
                name.substr(0, name.size() - 5).c_str(), res.time_s.value_or(0),
                res.refinement.converged ? "yes" : "no", best.cpu, best.total, best.coarse,
                best.band, best.rows, best.polish, best.check, other);
    if (res.refinement.escalations)
      for (const auto& e : *res.refinement.escalations)
        std::printf(
            "  escalated: rows_between %d, %d columns: %.5f s; rows_between %d, %d "
            "columns: %.5f s, %+.4f%%: its answer is the answer\n",
            e.rows_between, e.columns, e.time_s.value_or(0), e.fine_rows_between, e.fine_columns,
            e.fine_time_s.value_or(0),
            100 * (e.fine_time_s.value_or(0) / e.time_s.value_or(1) - 1));
    if (const auto& ck = res.refinement.check; ck && ck->fine_time_s)
      std::printf("  check: rows_between %d, %d columns: %.5f s, %+.4f%%\n", ck->fine_rows_between,
                  ck->fine_columns, *ck->fine_time_s,
                  100 * (*ck->fine_time_s / res.time_s.value_or(0) - 1));
    if (!res.refinement.converged) std::printf("  (%s)\n", res.refinement.not_converged.c_str());
    std::fflush(stdout);
  }
  std::printf("slowest (thread CPU): %.3f s\n", worst);
  return 0;
}
