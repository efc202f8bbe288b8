// The terrain drawing's geometry (render/terrain_map.hpp) on analytic surfaces: a plane's
// contours are straight, evenly spaced lines at their levels from border to border; a cone's are
// closed circles of radius (top - level) / slope; the bilinear height is exact on a bilinear
// surface; the interval is the round step; the hillshade follows the light from the upper left.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "render/terrain_map.hpp"

namespace optiline::render {
namespace {

/** A grid of `cols` x `rows` nodes `step` apart from (x0, y0), base `base`, heights z(x, y)
 *  above the base. */
model::SkiTerrainGrid grid_of(double x0, double y0, double step, int cols, int rows, double base,
                              const std::function<double(double, double)>& z) {
  model::SkiTerrainGrid g;
  g.x0_m = x0, g.y0_m = y0, g.dx_m = g.dy_m = step, g.cols = cols, g.rows = rows, g.base_m = base;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) g.z_m.push_back(z(x0 + c * step, y0 + r * step));
  return g;
}

bool on_border(const model::SkiTerrainGrid& g, double x, double y) {
  const double x1 = g.x0_m + (g.cols - 1) * g.dx_m, y1 = g.y0_m + (g.rows - 1) * g.dy_m;
  return std::abs(x - g.x0_m) < 1e-9 || std::abs(x - x1) < 1e-9 || std::abs(y - g.y0_m) < 1e-9 ||
         std::abs(y - y1) < 1e-9;
}

TEST(TerrainMap, PlaneContoursAreStraightEvenlySpacedLinesAtTheirLevels) {
  // Break seen: crossing() taking the edge's midpoint (t = 0.5) instead of interpolating: points
  // off their level by up to 0.17 m.
  const double a = 0.05, b = -0.27, base = 1000.3;  // rises to +x, falls down the fall line
  const auto g =
      grid_of(-15, 0, 0.7, 43, 180, base, [&](double x, double y) { return a * x + b * y; });
  const auto lines = trace_contours(g, 2);
  // Levels: every multiple of 2 m within the heights, once each.
  const HeightRange range = height_range(g);
  const int k_lo = static_cast<int>(std::ceil((base + range.lo_m) / 2));
  const int k_hi = static_cast<int>(std::floor((base + range.hi_m) / 2));
  ASSERT_EQ(static_cast<int>(lines.size()), k_hi - k_lo + 1);
  const double grad = std::hypot(a, b);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const ContourLine& l = lines[i];
    EXPECT_DOUBLE_EQ(l.level_m, 2.0 * (k_lo + static_cast<int>(i)));
    EXPECT_EQ(l.index, static_cast<int>(std::lround(l.level_m / 2)) % 5 == 0) << l.level_m;
    EXPECT_FALSE(l.closed);
    ASSERT_GE(l.xs.size(), 2u);
    // Every point on the level's straight line, the line from one border to another.
    for (std::size_t p = 0; p < l.xs.size(); ++p)
      EXPECT_NEAR(base + a * l.xs[p] + b * l.ys[p], l.level_m, 1e-9) << l.level_m;
    EXPECT_TRUE(on_border(g, l.xs.front(), l.ys.front()));
    EXPECT_TRUE(on_border(g, l.xs.back(), l.ys.back()));
    // Evenly spaced: the signed distance of the line from the origin's level line.
    if (i > 0) {
      const double d0 = (a * lines[i - 1].xs[0] + b * lines[i - 1].ys[0]) / grad;
      const double d1 = (a * l.xs[0] + b * l.ys[0]) / grad;
      EXPECT_NEAR(d1 - d0, 2 / grad, 1e-9);
    }
  }
}

TEST(TerrainMap, ConeContoursAreCirclesOfTheRightRadii) {
  // Break seen: trace_contours' walk not marking rings closed (closed false, no repeated point).
  const double top = 30, slope = 0.6, cx = 1.3, cy = 2.1;  // a cone, heights above the base
  const auto g = grid_of(-25, -25, 0.5, 101, 101, 1500, [&](double x, double y) {
    return top - slope * std::hypot(x - cx, y - cy);
  });
  const auto lines = trace_contours(g, 2);
  std::map<double, int> rings;
  for (const ContourLine& l : lines) {
    const double radius = (1500 + top - l.level_m) / slope;
    if (radius > 20) continue;  // the grid's border cuts the larger ones
    ++rings[l.level_m];
    EXPECT_TRUE(l.closed) << l.level_m;
    EXPECT_EQ(l.xs.front(), l.xs.back());
    EXPECT_EQ(l.ys.front(), l.ys.back());
    // Linear interpolation along a cell's edge is off the cone by at most a few mm at 0.5 m
    // cells (more near the apex).
    const double tol = radius < 2 ? 0.06 : 0.01;
    for (std::size_t p = 0; p < l.xs.size(); ++p)
      EXPECT_NEAR(std::hypot(l.xs[p] - cx, l.ys[p] - cy), radius, tol) << l.level_m;
    EXPECT_GT(l.xs.size(), 8u);
  }
  // One ring per level from the apex down to a radius of 20 m: 1530 m is the apex itself.
  EXPECT_EQ(rings.size(), 6u);  // 1518 ... 1528 m: radii 20 ... 3.3 m
  for (const auto& [level, n] : rings) EXPECT_EQ(n, 1) << level;
}

TEST(TerrainMap, BilinearHeightIsExactOnABilinearSurface) {
  // Break seen: grid_height's fractions swapped (fu for fv): off by up to 0.9 m.
  auto z = [](double x, double y) { return 2 + 0.3 * x - 0.2 * y + 0.01 * x * y; };
  const auto g = grid_of(-3, 4, 1.5, 9, 7, 0, z);
  for (double x = -3; x <= 9; x += 0.37)
    for (double y = 4; y <= 13; y += 0.41) EXPECT_NEAR(grid_height(g, x, y), z(x, y), 1e-12);
  // Clamped outside the grid.
  EXPECT_NEAR(grid_height(g, -10, 4), z(-3, 4), 1e-12);
}

TEST(TerrainMap, IntervalIsTheRoundStepForAtMost24Lines) {
  // Break seen: the 5 of the 1-2-5 steps taken as 4: 0.4 m and 4 m steps.
  EXPECT_DOUBLE_EQ(contour_interval(3), 0.5);
  EXPECT_DOUBLE_EQ(contour_interval(13), 1);
  EXPECT_DOUBLE_EQ(contour_interval(35), 2);
  EXPECT_DOUBLE_EQ(contour_interval(100), 5);
  EXPECT_DOUBLE_EQ(contour_interval(121), 10);  // 24.2 lines of 5 m
  EXPECT_DOUBLE_EQ(contour_interval(900), 50);
}

TEST(TerrainMap, HillshadeIsLitFromTheUpperLeft) {
  // Break seen: the light's horizontal part from +x, +y: the two facing slopes swap.
  const auto flat = grid_of(0, 0, 1, 5, 5, 0, [](double, double) { return 0.0; });
  EXPECT_NEAR(hillshade(flat, 2, 2), std::sqrt(0.5), 1e-12);  // sun 45 deg high
  // A 45 deg slope facing the light (rising to +x and +y: facing -x, -y) is lit fully.
  const auto facing =
      grid_of(0, 0, 1, 5, 5, 0, [](double x, double y) { return (x + y) / std::sqrt(2.0); });
  EXPECT_NEAR(hillshade(facing, 2, 2), 1, 1e-12);
  // The same slope facing away is in the dark.
  const auto away =
      grid_of(0, 0, 1, 5, 5, 0, [](double x, double y) { return -(x + y) / std::sqrt(2.0); });
  EXPECT_NEAR(hillshade(away, 2, 2), 0, 1e-12);
}

}  // namespace
}  // namespace optiline::render
