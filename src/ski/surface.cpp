// The ground of a terrain course (src/ski/README.md §Terrain): the raster sampled on a grid in
// course coordinates, bilinear heights and normals, the 3-D segment and turn the engine uses.
#include "ski/surface.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "core/json_reader.hpp"
#include "ski/course_geo.hpp"
#include "ski/dp.hpp"
#include "terrain/terrain.hpp"

namespace optiline::ski {
namespace {

/** Grid nodes the terrain is sampled on at most (a 1 m grid over 2 km x 1 km). */
constexpr double kMaxSamples = 2e6;
/** The grid's finest spacing, m: finer than any raster this is meant for (lidar DEMs: 0.5-2 m). */
constexpr double kFinestStepM = 0.5;

std::string fmt(double v) { return core::json_number_text(v); }

/** Cell index and fraction of coordinate t (in cells) on an axis of n nodes, clamped. */
inline void cell_of(double t, int n, int& i, double& f) noexcept {
  const double top = static_cast<double>(n - 1);
  t = std::clamp(t, 0.0, top);
  i = std::min(static_cast<int>(t), n - 2);
  f = t - i;
}

}  // namespace

Surface::Surface(double x0_m, double y0_m, double dx_m, double dy_m, int cols, int rows,
                 std::vector<double> z_m, double base_m)
    : x0_(x0_m),
      y0_(y0_m),
      dx_(dx_m),
      dy_(dy_m),
      base_(base_m),
      inv_dx_(1 / dx_m),
      inv_dy_(1 / dy_m),
      cols_(cols),
      rows_(rows),
      z_(std::move(z_m)) {}

SurfacePoint Surface::at(double x_m, double y_m) const noexcept {
  int c = 0, r = 0;
  double fx = 0, fy = 0;
  cell_of((x_m - x0_) / dx_, cols_, c, fx);
  cell_of((y_m - y0_) / dy_, rows_, r, fy);
  const double z00 = node_z_m(c, r), z10 = node_z_m(c + 1, r);
  const double z01 = node_z_m(c, r + 1), z11 = node_z_m(c + 1, r + 1);
  SurfacePoint p;
  p.z_m = (z00 * (1 - fx) + z10 * fx) * (1 - fy) + (z01 * (1 - fx) + z11 * fx) * fy;
  const double zx = ((z10 - z00) * (1 - fy) + (z11 - z01) * fy) / dx_;
  const double zy = ((z01 - z00) * (1 - fx) + (z11 - z10) * fx) / dy_;
  const double norm = std::sqrt(1 + zx * zx + zy * zy);
  p.nx = -zx / norm;
  p.ny = -zy / norm;
  p.nz = 1 / norm;
  return p;
}

double Surface::mean_slope_deg(double x_m, double y0_m, double y1_m) const noexcept {
  const double drop = at(x_m, y0_m).z_m - at(x_m, y1_m).z_m;
  return std::atan2(drop, y1_m - y0_m) * (180 / M_PI);
}

std::shared_ptr<const Surface> sample_terrain(const Course& course, const std::string& path,
                                              int band) {
  if (!std::filesystem::exists(path))
    throw core::InputError(course.source + "#/terrain/file", "no such raster file: " + path);
  const terrain::Terrain ground({path}, band);
  const CourseProjection proj(*course.geo, 0.0);  // terrain courses: y is horizontal
  auto height = [&](double x, double y, const std::string& place) {
    double lat = 0, lon = 0, alt = 0;
    proj.to_geo(x, y, lat, lon, alt);
    return ground.require_height_m(lat, lon, place + " of " + course.source);
  };
  const double h0 = height(course.start_x_m, course.start_y_m, "the start");
  for (std::size_t i = 0; i < course.gates.size(); ++i)
    height(course.gates[i].x_m, course.gates[i].y_m, "gate " + std::to_string(i + 1));
  height(course.finish_x_min_m, course.finish_y_m, "the finish");
  height(course.finish_x_max_m, course.finish_y_m, "the finish");
  const double x0 = course.corridor_x_min_m, x1 = course.corridor_x_max_m;
  const double y0 = course.start_y_m, y1 = course.finish_y_m;
  const double step = std::max(kFinestStepM, std::sqrt((x1 - x0) * (y1 - y0) / kMaxSamples));
  const int cols = static_cast<int>(std::ceil((x1 - x0) / step)) + 1;
  const int rows = static_cast<int>(std::ceil((y1 - y0) / step)) + 1;
  const double dx = (x1 - x0) / (cols - 1), dy = (y1 - y0) / (rows - 1);
  std::vector<double> z(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = c + 1 == cols ? x1 : x0 + c * dx, y = r + 1 == rows ? y1 : y0 + r * dy;
      z[static_cast<std::size_t>(r) * cols + c] =
          height(x, y, "the corridor at x = " + fmt(x) + " m, y = " + fmt(y) + " m") - h0;
    }
  }
  return std::make_shared<const Surface>(x0, y0, dx, dy, cols, rows, std::move(z), h0);
}

SurfaceSegment surface_segment(const SurfacePoint& p0, const SurfacePoint& p1, double x0, double y0,
                               double x1, double y1, double g_mps2, double mu) noexcept {
  const double dx = x1 - x0, dy = y1 - y0, dz = p1.z_m - p0.z_m;
  SurfaceSegment s;
  s.l_m = std::sqrt(dx * dx + dy * dy + dz * dz);
  s.ux = dx / s.l_m;
  s.uy = dy / s.l_m;
  s.uz = dz / s.l_m;
  s.a_mps2 = g_mps2 * (-s.uz) - g_mps2 * mu * (0.5 * (p0.nz + p1.nz));
  return s;
}

bool surface_bends(const Surface& ground, double z0_m, double z1_m, double x0, double y0, double x1,
                   double y1) noexcept {
  double departure = 0;
  for (int p = 1; p < kSubChords; ++p) {
    const double f = static_cast<double>(p) / kSubChords;
    const double z = ground.height_m(x0 + (x1 - x0) * f, y0 + (y1 - y0) * f);
    departure = std::max(departure, std::fabs(z - (z0_m + (z1_m - z0_m) * f)));
  }
  return departure > kBendToleranceM;
}

SurfacePath surface_path(const Surface& ground, const SurfacePoint& p0, const SurfacePoint& p1,
                         double x0, double y0, double x1, double y1, double g_mps2,
                         double mu) noexcept {
  SurfacePath path;
  path.chord = surface_segment(p0, p1, x0, y0, x1, y1, g_mps2, mu);
  path.l_m[0] = path.chord.l_m;
  path.a_mps2[0] = path.chord.a_mps2;
  if (!surface_bends(ground, p0.z_m, p1.z_m, x0, y0, x1, y1)) return path;
  // The ground at the quarter points of the horizontal path: the sub-chords' ends.
  path.parts = kSubChords;
  std::array<SurfacePoint, kSubChords + 1> q;
  std::array<double, kSubChords + 1> qx, qy;
  for (std::size_t p = 0; p <= kSubChords; ++p) {
    const double f = static_cast<double>(p) / kSubChords;
    qx[p] = p == kSubChords ? x1 : x0 + (x1 - x0) * f;
    qy[p] = p == kSubChords ? y1 : y0 + (y1 - y0) * f;
    q[p] = p == 0 ? p0 : p == kSubChords ? p1 : ground.at(qx[p], qy[p]);
  }
  for (std::size_t p = 0; p < kSubChords; ++p) {
    const SurfaceSegment s =
        surface_segment(q[p], q[p + 1], qx[p], qy[p], qx[p + 1], qy[p + 1], g_mps2, mu);
    path.l_m[p] = s.l_m;
    path.a_mps2[p] = s.a_mps2;
  }
  return path;
}

double SurfaceTurnRules::entry_speed(double cv, const SurfaceTurn& t, double nz_b) const noexcept {
  if (no_elimination) return cv;
  switch (kind) {
    case TurnModelKind::kCarve: {
      CarveRule r = carve;
      r.g_cos = g_mps2 * nz_b;
      return r.entry_speed_any(cv, t.s, t.c, t.chord2);
    }
    case TurnModelKind::kRadius:
      return radius.entry_speed(cv, t.s, t.chord2);
    default:
      return cv * turn_factor(penalty, false, t.c);
  }
}

}  // namespace optiline::ski
