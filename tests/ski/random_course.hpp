#pragma once
/** Seeded random giant-slalom courses for the mesh-independence study (the suite's subset in
 *  tests/ski/mesh_study_test.cpp, the full study in tests/bench/ski_mesh_study_bench.cpp): what
 *  a course nobody tuned the engine for looks like. Header-only so the benchmark and the tests
 *  draw the same courses from the same seed. */
#include <cstdio>
#include <random>
#include <string>

#include "ski/course.hpp"

namespace optiline::ski::test {

/** Course JSON for `seed`: slope 10-30 deg, 5-8 gates 14-24 m apart alternating sides, poles
 *  2-7 m off the fall line on the side the line passes them, widths 4-8 m (or to the corridor
 *  edge), corridor +-15 m, skier
 *  mu 0-0.1 and k 0.001-0.006 1/m, the default (carve) turn model and mesh. */
inline std::string random_course_json(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto round2 = [](double v) { return static_cast<double>(static_cast<long>(v * 100)) / 100; };
  const double slope = round2(10 + 20 * u(rng));
  const int gates = 5 + static_cast<int>(u(rng) * 4) % 4;
  const bool first_right = u(rng) < 0.5;
  std::string g;
  double y = 0;
  char buf[256];
  for (int i = 0; i < gates; ++i) {
    y += round2(14 + 10 * u(rng));
    const bool right = (i % 2 == 0) == first_right;
    // A "right" pass (x > pole) round a pole right of the fall line, a "left" one round a pole
    // left of it: the line has to swing out round every pole (a GS course).
    const double off = round2(2 + 5 * u(rng));
    const double x = right ? off : -off;
    const double width = u(rng) < 0.8 ? round2(4 + 4 * u(rng)) : 0;
    if (width > 0) {
      std::snprintf(buf, sizeof buf, "%s{\"x\": %g, \"y\": %g, \"pass\": \"%s\", \"width\": %g}",
                    i ? ", " : "", x, y, right ? "right" : "left", width);
    } else {
      std::snprintf(buf, sizeof buf, "%s{\"x\": %g, \"y\": %g, \"pass\": \"%s\"}", i ? ", " : "", x,
                    y, right ? "right" : "left");
    }
    g += buf;
  }
  const double mu = round2(0.1 * u(rng));
  const double k = static_cast<double>(static_cast<long>((0.001 + 0.005 * u(rng)) * 1e5)) / 1e5;
  std::snprintf(buf, sizeof buf,
                "\"format\": \"optiline-course/1\", \"name\": \"random %u\", \"slope_deg\": %g, "
                "\"corridor\": {\"x_min\": -15, \"x_max\": 15}, \"start\": {\"x\": 0, \"y\": 0}, "
                "\"finish\": {\"x_min\": -5, \"x_max\": 5, \"y\": %g}, "
                "\"skier\": {\"mu\": %g, \"k\": %g}, ",
                seed, slope, y + 15, mu, k);
  return std::string("{") + buf + "\"gates\": [" + g + "]}";
}

/** The course for `seed`, parsed. */
inline Course random_course(unsigned seed) {
  return parse_course(random_course_json(seed), "random:" + std::to_string(seed));
}

}  // namespace optiline::ski::test
