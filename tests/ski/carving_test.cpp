// The carved-turn check (carving.hpp): Menger curvature against circles, and the per-gate check
// on lines whose radii are known.
#include <gtest/gtest.h>

#include <cmath>

#include "ski/carving.hpp"
#include "ski/optimizer.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

TEST(Carving, MengerCurvatureOfPointsOnACircleIsOneOverItsRadius) {
  for (double radius : {0.5, 7.0, 15.0, 300.0}) {
    for (double step : {0.01, 0.3, 1.2}) {  // angle between the points, rad
      const double k = menger_curvature(
          radius * std::cos(0), radius * std::sin(0), radius * std::cos(step),
          radius * std::sin(step), radius * std::cos(2.5 * step), radius * std::sin(2.5 * step));
      EXPECT_NEAR(k, 1 / radius, 1e-9 / radius) << radius << " " << step;
    }
  }
  EXPECT_EQ(menger_curvature(0, 0, 1, 1, 2, 2), 0.0);  // collinear
}

TEST(Carving, GateTurnsOnALineOfKnownRadius) {
  // Gate at y = 10 passed on a circle of radius 12 m through every row (rows every 2 m).
  const Course c = test::course_from(
      R"("slope_deg": 15, "corridor": {"x_min": -20, "x_max": 20}, "start": {"x": 0, "y": 0},
      "gates": [{"x": 0, "y": 10, "pass": "through"}], "finish": {"x_min": -20, "x_max": 20, "y": 20})");
  const Mesh mesh = build_mesh(c, 8, 4);
  for (double radius : {12.0, 40.0}) {
    std::vector<model::SkiNode> line;
    for (const MeshRow& row : mesh.rows) {
      model::SkiNode n;
      n.y = row.y_m;
      n.x = radius - std::sqrt(radius * radius - (row.y_m - 10) * (row.y_m - 10));
      line.push_back(n);
    }
    line.front().x = 0;  // the start is fixed; its corner is not the gate's
    const model::SkiCarving k = check_carving(mesh, line);
    EXPECT_EQ(k.carving_radius_m, 15);  // FIS GS 30 m sidecut x cos 60 deg
    EXPECT_EQ(k.sidecut_radius_m, 30);
    ASSERT_EQ(k.gates.size(), 1u);
    ASSERT_TRUE(k.gates[0].radius_m);
    EXPECT_NEAR(*k.gates[0].radius_m, radius, 1e-9 * radius);
    EXPECT_EQ(k.gates[0].carvable, radius >= 15);
    // Against another ski's carving radius: 10 m carves both, 45 m neither.
    for (double carving : {10.0, 45.0}) {
      const model::SkiCarving o = check_carving(mesh, line, carving);
      EXPECT_EQ(o.carving_radius_m, carving);
      EXPECT_EQ(o.sidecut_radius_m, 2 * carving);
      ASSERT_EQ(o.gates.size(), 1u);
      EXPECT_EQ(o.gates[0].carvable, radius >= carving) << radius << " vs " << carving;
    }
  }
  // A straight line has no radius and carves.
  std::vector<model::SkiNode> straight;
  for (const MeshRow& row : mesh.rows) straight.push_back({1.0, row.y_m, 0, 0, 0, 0, 0});
  const model::SkiCarving s = check_carving(mesh, straight);
  ASSERT_EQ(s.gates.size(), 1u);
  EXPECT_FALSE(s.gates[0].radius_m);
  EXPECT_TRUE(s.gates[0].carvable);
}

TEST(Carving, TheResultCarriesTheCheckPerGate) {
  const Course c = load_course("embedded:gs-symmetric");
  const model::SkiResult r = solve_course(c, test::serial_options(12, 3));
  ASSERT_EQ(r.carving.gates.size(), c.gates.size());
  for (std::size_t g = 0; g < c.gates.size(); ++g) EXPECT_EQ(r.carving.gates[g].gate, int(g));
  EXPECT_EQ(r.carving.carving_radius_m, 15);  // eq. 29 has no radius: the FIS GS ski's
}

TEST(Carving, TheCheckUsesTheSolvesMinimumRadius) {
  // The radius model at R_min = 12 m (a slalom-like ski): the check is against 12 m, and the
  // polished line, whose every node carves 12 m, passes it at every gate, though its turns are
  // tighter than the 15 m a fixed check would hold them to.
  const Course c = load_course("embedded:gs-symmetric");
  SolveOptions o = test::serial_options(16, 3);
  o.turn_model = TurnModelKind::kRadius;
  o.min_radius_m = 12;
  const model::SkiResult r = solve_course(c, o);
  ASSERT_TRUE(r.time_s);
  EXPECT_EQ(r.carving.carving_radius_m, 12);
  EXPECT_EQ(r.carving.sidecut_radius_m, 24);
  ASSERT_EQ(r.carving.gates.size(), c.gates.size());
  int tighter_than_15 = 0;
  for (const model::SkiGateTurn& g : r.carving.gates) {
    ASSERT_TRUE(g.radius_m);
    EXPECT_GE(*g.radius_m, 12 * (1 - 1e-9)) << "gate " << g.gate;
    EXPECT_TRUE(g.carvable) << "gate " << g.gate;
    tighter_than_15 += *g.radius_m < 15;
  }
  EXPECT_GE(tighter_than_15, 3);
  // Checked again from the reported line, which lies on the course's rows (the radius model's
  // search rows are splined onto them).
  const Mesh mesh = build_mesh(c, 16, 3);
  const model::SkiCarving k = check_carving(mesh, r.line, 12);
  ASSERT_EQ(k.gates.size(), r.carving.gates.size());
  for (std::size_t g = 0; g < k.gates.size(); ++g) {
    EXPECT_EQ(k.gates[g].carvable, r.carving.gates[g].carvable);
    EXPECT_EQ(k.gates[g].radius_m, r.carving.gates[g].radius_m);
  }
}

}  // namespace
}  // namespace optiline::ski
