// Mesh construction, src/ski/README.md §Mesh: node coordinates on small courses.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "ski/mesh.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

TEST(Mesh, NodeCoordinatesOfASmallCourse) {
  const Course c = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": -6, "x_max": 6},
      "start": {"x": 1, "y": 0},
      "gates": [{"x": 2, "y": 10, "pass": "right", "width": 3}, {"x": -1, "y": 16, "pass": "left"},
                {"x": 0.5, "y": 22, "pass": "through"}],
      "finish": {"x_min": -2, "x_max": 2, "y": 30}, "clearance": 0.5)");
  const Mesh m = build_mesh(c, 4, 1);
  ASSERT_EQ(m.row_count(), 9);  // start, b, gate, b, gate, b, gate, b, finish
  EXPECT_EQ(m.columns, 4);
  EXPECT_EQ(m.rows_between, 1);
  const RowKind kinds[] = {RowKind::kStart,   RowKind::kBetween, RowKind::kGate,
                           RowKind::kBetween, RowKind::kGate,    RowKind::kBetween,
                           RowKind::kGate,    RowKind::kBetween, RowKind::kFinish};
  const double ys[] = {0, 5, 10, 13, 16, 19, 22, 26, 30};
  for (int r = 0; r < 9; ++r) {
    EXPECT_EQ(m.rows[r].kind, kinds[r]) << r;
    EXPECT_DOUBLE_EQ(m.rows[r].y_m, ys[r]) << r;
  }
  EXPECT_EQ(m.rows[0].x_m, (std::vector<double>{1}));
  EXPECT_EQ(m.rows[1].x_m, (std::vector<double>{-6, -2, 2, 6}));
  EXPECT_EQ(m.rows[2].gate, 0);
  EXPECT_EQ(m.rows[2].x_m, (std::vector<double>{2.5, 2.5 + 2.5 * 1 / 3, 2.5 + 2.5 * 2 / 3,
                                                5}));  // pole+clearance .. pole+width
  EXPECT_EQ(m.rows[4].gate, 1);
  EXPECT_EQ(m.rows[4].x_m,
            (std::vector<double>{-6, -4.5, -3, -1.5}));  // corridor edge .. pole-clearance
  EXPECT_EQ(m.rows[6].x_m, (std::vector<double>{0.5}));  // through: one node
  EXPECT_EQ(m.rows[8].x_m, (std::vector<double>{-2, -2 + 4.0 * 1 / 3, -2 + 4.0 * 2 / 3, 2}));
  EXPECT_EQ(m.rows[2].x_min_m, 2.5);
  EXPECT_EQ(m.rows[2].x_max_m, 5);
}

TEST(Mesh, BetweenRowsAreEvenlySpacedInY) {
  const Course c = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": 0, "x_max": 1},
      "start": {"x": 0, "y": 2}, "finish": {"x_min": 1, "x_max": 1, "y": 9})");
  const Mesh m = build_mesh(c, 2, 6);
  ASSERT_EQ(m.row_count(), 8);
  for (int i = 1; i <= 6; ++i) EXPECT_DOUBLE_EQ(m.rows[i].y_m, 2 + 7.0 * i / 7);
  EXPECT_EQ(m.size(7), 1);  // point finish
  EXPECT_EQ(m.size(3), 2);
}

TEST(Mesh, RejectsFewerThanTwoColumns) {
  const Course c = test::course_from(R"("slope_deg": 15, "corridor": {"x_min": 0, "x_max": 1},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": 1, "x_max": 1, "y": 9})");
  EXPECT_THROW((void)build_mesh(c, 1, 0), core::InputError);
  EXPECT_THROW((void)build_mesh(c, 4097, 0), core::InputError);
  EXPECT_THROW((void)build_mesh(c, 3, -1), core::InputError);
  EXPECT_NO_THROW((void)build_mesh(c, 2, 0));
}

}  // namespace
}  // namespace optiline::ski
