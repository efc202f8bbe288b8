#pragma once
/** Shared helpers of the ski tests: small courses written inline, DP options from a course,
 *  the analytic oracles of SKI.md section 6 and brute-force enumeration. */
#include <string>
#include <vector>

#include "ski/course.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"

namespace optiline::ski::test {

/** DP options taken from a course (skier, penalty, slope, model). */
DpOptions options_for(const Course& c, bool no_elimination = false, bool exact = false);

/** Solve options for a serial solve on `columns` x `rows_between`, without a progress line. */
SolveOptions serial_options(int columns, int rows_between);

/** Parses an inline course; `body` is the JSON text after the format field. */
Course course_from(const std::string& body);

/** Cycloid brachistochrone time from rest to (x, y) under g sin(alpha), s. */
double cycloid_time(double x_m, double y_m, double slope_deg, double g_mps2 = 9.81);

/** Best line over every line of the mesh (product of the row sizes), by re-simulation. */
DpSolution brute_force(const Mesh& mesh, const DpOptions& options);

}  // namespace optiline::ski::test
