#pragma once
/** Shared helpers of the ski tests: small courses written inline, DP options from a course,
 *  the analytic oracles (src/ski/README.md §Test oracles) and brute-force enumeration. */
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "model/ski_result.hpp"
#include "ski/course.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"

namespace optiline::ski::test {

/** DP options taken from a course (skier, penalty, slope, model). */
DpOptions options_for(const Course& c, bool no_elimination = false, bool exact = false);

/** Solve options for a serial solve on `columns` x `rows_between`, without a progress line. */
SolveOptions serial_options(int columns, int rows_between);

/** Parses an inline course; `body` is the JSON text after the format field. Without a "turn" in
 *  `body` the course uses eq. 29 (the turn model the tests written before the carve default
 *  were designed for), not the file default. */
Course course_from(const std::string& body);

/** load_course(name) with eq. 29 as its turn model (tests of eq. 29's own behaviour). */
Course penalty_course(const std::string& name);

/** Cycloid brachistochrone time from rest to (x, y) under g sin(alpha), s. */
double cycloid_time(double x_m, double y_m, double slope_deg, double g_mps2 = 9.81);

/** Best line over every line of the mesh (product of the row sizes), by re-simulation. */
DpSolution brute_force(const Mesh& mesh, const DpOptions& options);

/** How random_tiny_course draws: each gate and then the finish lie round(step_min_m +
 *  step_span_m u) m below the last, a share `through` of the gates are "through" and the rest
 *  split evenly between "right" and "left", mu = round(u mu_max_pct) / 100 and k likewise. */
struct TinyDraw {
  double step_min_m, step_span_m;
  double through;
  double mu_max_pct, k_max_pct;
};

/** A random tiny course for brute-force checks: 1-2 gates at whole metres in a 12 m corridor
 *  (x in [-5, 5]), a finish line across it, a random skier (carry 1 or 0.95). Draws from `rng` in
 *  a fixed order (gate count; per gate its step, x and pass; the finish step; mu, k, carry), so a
 *  caller that draws more afterwards gets the same courses for the same seed. */
Course random_tiny_course(std::mt19937& rng, const TinyDraw& draw);

/** The polyline through (x[i], y[i]) on the rows of `to`: x linear in y between its points,
 *  clamped to each row's interval (the same continuous line on other rows). */
std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& y,
                             const Mesh& to);

/** The y of every row of `mesh`. */
std::vector<double> row_ys_of(const Mesh& mesh);

/** `f` throws a core::InputError whose message contains `part` (a failure otherwise). */
inline void expect_error(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing \"" << part << "\"";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

/** The optimal line's time at the start of sector `sector` (1-based). */
inline double sector_start(const model::SkiResult& r, int sector) {
  return sector == 1 ? 0.0 : r.splits[static_cast<std::size_t>(sector - 2)].t_s;
}

}  // namespace optiline::ski::test
