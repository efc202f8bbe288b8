// Mesh-independence study of the default solve (issue 22; src/ski/README.md): per course, every
// pairing of rows_between and columns, the default time against the finest pairing's, whether it
// is converged, and whether it stays above its no-elimination bound. Courses: the embedded
// examples and seeded random courses (tests/ski/random_course.hpp). Prints a table and a
// summary; never a pass/fail test. The suite runs a small subset
// (tests/ski/slow_test.cpp, MeshStudy.*).
//
//   bench_ski_mesh_study [--random N] [--seed S] [--no-examples] [--rows 3,5,8,12]
//                        [--columns 32,64,128] [--default] [course ...]
//   bench_ski_mesh_study --write-course SEED   (the random course's JSON on stdout, for the CLI)
//
// --default solves each course once on its own mesh (no rows_between or columns given: the
// course's, or the defaults where it names none), the way `optiline ski COURSE` does. Every
// result that is not converged is listed after the table with its reason.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "tests/ski/random_course.hpp"

using namespace optiline::ski;
namespace model = optiline::model;
using optiline::bench::wall_s;

namespace {

std::vector<int> int_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::atoi(item.c_str()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int random = 20;
  unsigned seed = 2200;
  bool examples = true, course_mesh = false;
  std::vector<int> rows = {3, 5, 8, 12}, columns = {32, 64, 128};
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--write-course" && i + 1 < argc) {
      std::printf("%s\n",
                  test::random_course_json(static_cast<unsigned>(std::atoi(argv[++i]))).c_str());
      return 0;
    }
    if (a == "--random" && i + 1 < argc) {
      random = std::atoi(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = static_cast<unsigned>(std::atoi(argv[++i]));
    } else if (a == "--default") {
      course_mesh = true;
    } else if (a == "--no-examples") {
      examples = false;
    } else if (a == "--rows" && i + 1 < argc) {
      rows = int_list(argv[++i]);
    } else if (a == "--columns" && i + 1 < argc) {
      columns = int_list(argv[++i]);
    } else {
      names.push_back(a);
    }
  }
  std::vector<Course> courses;
  if (examples && names.empty())
    for (const std::string& n : embedded_course_names())
      courses.push_back(load_course("embedded:" + n));
  for (const std::string& n : names) courses.push_back(load_course(n));
  for (int r = 0; r < random; ++r)
    courses.push_back(test::random_course(seed + static_cast<unsigned>(r)));

  std::printf(
      "default solve (carve model unless the course names another), serial; time s per "
      "rows_between x columns; dev = largest |time / finest - 1|\n");
  if (course_mesh) rows = columns = {0};  // one solve each, on the course's own mesh
  std::printf("%-28s", "course");
  for (int rb : rows)
    for (int c : columns)
      std::printf(" %8s",
                  course_mesh ? "own" : (std::to_string(rb) + "x" + std::to_string(c)).c_str());
  std::printf(" %8s %6s %5s %6s %7s\n", "ne s", "dev %", "conv", "below", "wall s");
  int within = 0, total = 0, below_total = 0, conv_total = 0, results = 0;
  std::vector<std::string> reasons;  // every result that is not converged, with its reason
  double worst = 0;
  for (const Course& c : courses) {
    std::vector<double> t;
    double ne = 0, wall = 0;
    int conv = 0, below = 0;
    for (int rb : rows) {
      for (int col : columns) {
        SolveOptions o;
        o.backend = model::Backend::kSerial;
        o.progress = false;
        if (!course_mesh) {
          o.rows_between = rb;
          o.columns = col;
        }
        const double w0 = wall_s();
        const auto res = solve_course(c, o);
        wall += wall_s() - w0;
        t.push_back(res.time_s.value_or(NAN));
        conv += res.refinement.converged;
        const auto& rf = res.refinement;
        const std::string steps =
            rf.escalations ? " (" + std::to_string(rf.escalations->size()) + " escalation" +
                                 (rf.escalations->size() == 1 ? "" : "s") + ")"
                           : "";
        if (!rf.converged)
          reasons.push_back(c.name + " " + std::to_string(res.mesh.rows_between) + "x" +
                            std::to_string(res.mesh.columns) + steps + ": " + rf.not_converged);
        const double bound = res.no_elimination.time_s.value_or(0);
        ne = std::max(ne, bound);
        below += res.time_s && *res.time_s < bound;
      }
    }
    const double finest = t.back();
    double dev = 0;
    for (double v : t) dev = std::max(dev, std::fabs(v / finest - 1));
    std::printf("%-28s", c.name.substr(0, 28).c_str());
    for (double v : t) std::printf(" %8.4f", v);
    std::printf(" %8.4f %6.3f %2d/%-2zu %6d %7.1f\n", ne, 100 * dev, conv, t.size(), below, wall);
    std::fflush(stdout);
    ++total;
    conv_total += conv;
    results += static_cast<int>(t.size());
    within += dev <= 2e-3;
    below_total += below;
    worst = std::max(worst, dev);
  }
  std::printf(
      "\n%d of %d courses within 0.2%% of their finest pairing; worst %.3f%%; %d results "
      "below their no-elimination bound\n",
      within, total, 100 * worst, below_total);
  std::printf("%d of %d results converged\n", conv_total, results);
  for (const std::string& r : reasons) std::printf("  not converged: %s\n", r.c_str());
  return 0;
}
