// The ground of a terrain course for the plates (terrain_map.hpp, render/README.md §Terrain).
#include "render/terrain_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace optiline::render {

bool grid_usable(const model::SkiTerrainGrid& g) {
  return g.cols >= 2 && g.rows >= 2 && g.dx_m > 0 && g.dy_m > 0 && std::isfinite(g.dx_m) &&
         std::isfinite(g.dy_m) &&
         g.z_m.size() == static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
}

double grid_height(const model::SkiTerrainGrid& g, double x_m, double y_m) {
  if (!grid_usable(g)) return 0;
  const double u = std::clamp((x_m - g.x0_m) / g.dx_m, 0.0, g.cols - 1.0);
  const double v = std::clamp((y_m - g.y0_m) / g.dy_m, 0.0, g.rows - 1.0);
  const int c = std::min(static_cast<int>(u), g.cols - 2);
  const int r = std::min(static_cast<int>(v), g.rows - 2);
  const double fu = u - c, fv = v - r;
  const double z00 = node_height(g, c, r), z10 = node_height(g, c + 1, r);
  const double z01 = node_height(g, c, r + 1), z11 = node_height(g, c + 1, r + 1);
  return (z00 * (1 - fu) + z10 * fu) * (1 - fv) + (z01 * (1 - fu) + z11 * fu) * fv;
}

HeightRange height_range(const model::SkiTerrainGrid& g) {
  if (g.z_m.empty()) return {};
  const auto [lo, hi] = std::minmax_element(g.z_m.begin(), g.z_m.end());
  return {*lo, *hi};
}

double contour_interval(double range_m, int max_lines) {
  for (double decade = 0.1;; decade *= 10) {
    for (double m : {5.0, 10.0, 20.0}) {  // 0.5, 1, 2, 5, 10, 20, 50, ... m
      const double step = m * decade;
      if (range_m / step <= max_lines) return step;
    }
  }
}

namespace {

/** The grid's edges, numbered: horizontal edges (c, r)-(c + 1, r) first, then vertical edges
 *  (c, r)-(c, r + 1). */
struct EdgeIds {
  int cols, rows;
  std::int64_t horizontal(int c, int r) const {
    return static_cast<std::int64_t>(r) * (cols - 1) + c;
  }
  std::int64_t vertical(int c, int r) const {
    return static_cast<std::int64_t>(rows) * (cols - 1) + static_cast<std::int64_t>(r) * cols + c;
  }
  std::int64_t count() const { return vertical(0, rows - 1); }
};

/** Where the level crosses edge `e`, course metres (linear between its two nodes). */
std::pair<double, double> crossing(const model::SkiTerrainGrid& g, const EdgeIds& ids,
                                   std::int64_t e, double level) {
  const std::int64_t h_count = ids.vertical(0, 0);
  int c0, r0, c1, r1;
  if (e < h_count) {
    r0 = r1 = static_cast<int>(e / (g.cols - 1));
    c0 = static_cast<int>(e % (g.cols - 1));
    c1 = c0 + 1;
  } else {
    const std::int64_t k = e - h_count;
    r0 = static_cast<int>(k / g.cols);
    c0 = c1 = static_cast<int>(k % g.cols);
    r1 = r0 + 1;
  }
  const double za = node_height(g, c0, r0), zb = node_height(g, c1, r1);
  const double t = zb != za ? std::clamp((level - za) / (zb - za), 0.0, 1.0) : 0.5;
  return {g.x0_m + (c0 + t * (c1 - c0)) * g.dx_m, g.y0_m + (r0 + t * (r1 - r0)) * g.dy_m};
}

/** The segments of one level: for each crossed edge, the (at most two) edges it joins. */
std::vector<std::array<std::int64_t, 2>> level_links(const model::SkiTerrainGrid& g,
                                                     const EdgeIds& ids, double z) {
  std::vector<std::array<std::int64_t, 2>> links(static_cast<std::size_t>(ids.count()), {-1, -1});
  auto link = [&links](std::int64_t a, std::int64_t b) {
    for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      auto& l = links[static_cast<std::size_t>(from)];
      (l[0] < 0 ? l[0] : l[1]) = to;
    }
  };
  for (int r = 0; r + 1 < g.rows; ++r) {
    for (int c = 0; c + 1 < g.cols; ++c) {
      const double z0 = node_height(g, c, r), z1 = node_height(g, c + 1, r);
      const double z2 = node_height(g, c + 1, r + 1), z3 = node_height(g, c, r + 1);
      const bool b0 = z0 >= z, b1 = z1 >= z, b2 = z2 >= z, b3 = z3 >= z;
      // Edges: top (0-1), right (1-2), bottom (3-2), left (0-3).
      const std::int64_t top = ids.horizontal(c, r), right = ids.vertical(c + 1, r);
      const std::int64_t bottom = ids.horizontal(c, r + 1), left = ids.vertical(c, r);
      std::array<std::int64_t, 4> crossed{};
      int n = 0;
      if (b0 != b1) crossed[n++] = top;
      if (b1 != b2) crossed[n++] = right;
      if (b3 != b2) crossed[n++] = bottom;
      if (b0 != b3) crossed[n++] = left;
      if (n == 2) {
        link(crossed[0], crossed[1]);
      } else if (n == 4) {
        // A saddle: the centre's mean decides which diagonal pair of corners is joined.
        const bool centre = 0.25 * (z0 + z1 + z2 + z3) >= z;
        if (centre == b0) {  // corners 0 and 2 joined: cut off corners 1 and 3
          link(top, right);
          link(bottom, left);
        } else {  // cut off corners 0 and 2
          link(left, top);
          link(right, bottom);
        }
      }
    }
  }
  return links;
}

}  // namespace

std::vector<ContourLine> trace_contours(const model::SkiTerrainGrid& g, double interval_m) {
  std::vector<ContourLine> lines;
  if (!grid_usable(g) || !(interval_m > 0)) return lines;
  const EdgeIds ids{g.cols, g.rows};
  const HeightRange range = height_range(g);
  const auto k_lo = static_cast<std::int64_t>(std::ceil((g.base_m + range.lo_m) / interval_m));
  const auto k_hi = static_cast<std::int64_t>(std::floor((g.base_m + range.hi_m) / interval_m));
  for (std::int64_t k = k_lo; k <= k_hi; ++k) {
    const double level = static_cast<double>(k) * interval_m;
    const double z = level - g.base_m;  // above the start
    const auto links = level_links(g, ids, z);
    std::vector<bool> seen(links.size(), false);
    auto walk = [&](std::int64_t first) {
      ContourLine line;
      line.level_m = level;
      line.index = k % 5 == 0;
      std::int64_t prev = -1, e = first;
      while (e >= 0 && !seen[static_cast<std::size_t>(e)]) {
        seen[static_cast<std::size_t>(e)] = true;
        const auto [x, y] = crossing(g, ids, e, z);
        line.xs.push_back(x);
        line.ys.push_back(y);
        const auto& l = links[static_cast<std::size_t>(e)];
        const std::int64_t next = l[0] != prev ? l[0] : l[1];
        prev = e;
        e = next;
      }
      if (e == first && line.xs.size() > 2) {  // back at the start: a ring
        line.closed = true;
        line.xs.push_back(line.xs.front());
        line.ys.push_back(line.ys.front());
      }
      if (line.xs.size() >= 2) lines.push_back(std::move(line));
    };
    // Open lines from their ends (an edge with one link lies on the grid's border), then rings.
    for (std::size_t e = 0; e < links.size(); ++e) {
      if (!seen[e] && links[e][0] >= 0 && links[e][1] < 0) walk(static_cast<std::int64_t>(e));
    }
    for (std::size_t e = 0; e < links.size(); ++e) {
      if (!seen[e] && links[e][0] >= 0) walk(static_cast<std::int64_t>(e));
    }
  }
  return lines;
}

double hillshade(const model::SkiTerrainGrid& g, int c, int r) {
  const int c0 = std::max(0, c - 1), c1 = std::min(g.cols - 1, c + 1);
  const int r0 = std::max(0, r - 1), r1 = std::min(g.rows - 1, r + 1);
  const double dzdx = (node_height(g, c1, r) - node_height(g, c0, r)) / ((c1 - c0) * g.dx_m);
  const double dzdy = (node_height(g, c, r1) - node_height(g, c, r0)) / ((r1 - r0) * g.dy_m);
  // Normal (-dz/dx, -dz/dy, 1); light from -x, -y, 45 degrees up.
  const double n = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1);
  const double lh = std::cos(M_PI / 4) / std::sqrt(2.0), lz = std::sin(M_PI / 4);
  return std::clamp((dzdx * lh + dzdy * lh + lz) / n, 0.0, 1.0);
}

Rgb relief_color(double t, double shade) {
  // Pale green-grey valley to a warm pale stone top: low saturation, so the turbo speed colours
  // of the lines stay the loudest thing on the plate.
  t = std::clamp(t, 0.0, 1.0);
  constexpr Rgb lo{0.80, 0.87, 0.78}, mid{0.90, 0.89, 0.80}, hi{0.97, 0.95, 0.92};
  const Rgb a = t < 0.5 ? lo : mid, b = t < 0.5 ? mid : hi;
  const double u = t < 0.5 ? 2 * t : 2 * t - 1;
  // Shade 0.71 is a flat cell's; steeper cells facing the light brighten, away from it darken.
  const double k = std::clamp(0.62 + 0.5 * shade, 0.55, 1.05);
  auto mix = [u, k](double x, double y) { return std::clamp((x + (y - x) * u) * k, 0.0, 1.0); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace optiline::render
