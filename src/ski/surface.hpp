#pragma once
/** The ground a terrain course lies on (src/ski/README.md §Terrain): heights sampled from an
 *  elevation model on a regular grid in course coordinates (x across, y down the fall line, both
 *  horizontal metres), bilinear between grid nodes, with the unit normal of the bilinear patch.
 *  The segment model and the turn rules read a segment's grade, the slope's normal and the 3-D
 *  geometry of a turn from here (surface_segment, surface_turn); a plane course has no Surface. */
#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ski/course.hpp"

namespace optiline::ski {

/** A point of the ground: height relative to the start and the unit upward normal. */
struct SurfacePoint {
  double z_m = 0;  ///< height above the start's, m
  double nx = 0, ny = 0,
         nz = 1;  ///< unit normal, course axes (x right, y down the fall line, z up)
};

/** Heights on a grid of `cols` x `rows` nodes (dx_m, dy_m) apart from (x0_m, y0_m), row-major. */
class Surface {
 public:
  Surface(double x0_m, double y0_m, double dx_m, double dy_m, int cols, int rows,
          std::vector<double> z_m, double base_m);
  /** The start's height in the raster's vertical datum, m (heights are relative to it). */
  double base_m() const noexcept { return base_; }
  /** Height and normal at (x, y), bilinear in the grid cell holding the point (clamped to the
   *  grid: the course's corridor between the start and the finish is inside). */
  SurfacePoint at(double x_m, double y_m) const noexcept;
  /** The bilinear height at (x, y) as at() gives it, but with the cell found by multiplying by
   *  the inverse spacing (it may differ from at(x, y).z_m in the last bits): the cheap form
   *  surface_bends samples. */
  double height_m(double x_m, double y_m) const noexcept {
    const double tx = std::clamp((x_m - x0_) * inv_dx_, 0.0, static_cast<double>(cols_ - 1));
    const double ty = std::clamp((y_m - y0_) * inv_dy_, 0.0, static_cast<double>(rows_ - 1));
    const int c = std::min(static_cast<int>(tx), cols_ - 2),
              r = std::min(static_cast<int>(ty), rows_ - 2);
    const double fx = tx - c, fy = ty - r;
    const double z00 = node_z_m(c, r), z10 = node_z_m(c + 1, r);
    const double z01 = node_z_m(c, r + 1), z11 = node_z_m(c + 1, r + 1);
    return (z00 * (1 - fx) + z10 * fx) * (1 - fy) + (z01 * (1 - fx) + z11 * fx) * fy;
  }
  /** The mean grade from the start straight down to the finish's y, degrees (the course echo's
   *  slope_deg, for display and the plates). */
  double mean_slope_deg(double x_m, double y0_m, double y1_m) const noexcept;
  double x0_m() const noexcept { return x0_; }
  double y0_m() const noexcept { return y0_; }
  double dx_m() const noexcept { return dx_; }
  double dy_m() const noexcept { return dy_; }
  int cols() const noexcept { return cols_; }
  int rows() const noexcept { return rows_; }
  /** Height of grid node (c, r), m. */
  double node_z_m(int c, int r) const noexcept {
    return z_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) +
              static_cast<std::size_t>(c)];
  }

 private:
  double x0_, y0_, dx_, dy_, base_, inv_dx_, inv_dy_;
  int cols_, rows_;
  std::vector<double> z_;
};

/** Reads the course's terrain raster (`path`, band `band`) and samples it under the corridor
 *  from the start to the finish. Throws core::InputError naming the raster, the course and what
 *  is missing (a gate, the start or a corridor point outside the raster or on no data). */
std::shared_ptr<const Surface> sample_terrain(const Course& course, const std::string& path,
                                              int band);

/** A straight segment over the ground from (x0, y0) to (x1, y1): the 3-D chord between the
 *  heights at both ends (piecewise planar), its length and unit direction, and the acceleration
 *  along it without drag, g (drop / l) - g mu nz with nz the mean of both ends' normals' z. */
struct SurfaceSegment {
  double l_m = 0, ux = 0, uy = 0, uz = 0, a_mps2 = 0;
};
SurfaceSegment surface_segment(const SurfacePoint& p0, const SurfacePoint& p1, double x0, double y0,
                               double x1, double y1, double g_mps2, double mu) noexcept;

/** Sub-chords a segment is timed on where the ground bends under it (a fixed count, so the
 *  OpenCL kernel runs the same loop). */
inline constexpr int kSubChords = 4;
/** How far the ground may depart from a segment's chord, m, at one of its quarter points before
 *  the segment is timed on sub-chords instead (src/ski/README.md §Terrain, Segments). */
inline constexpr double kBendToleranceM = 0.01;

/** A segment over the ground as the engine times it: the chord between its ends (its direction
 *  is the segment's for the turns), and where the ground under the horizontal path departs from
 *  the chord by more than kBendToleranceM at a quarter point, the kSubChords chords between the
 *  ground at the quarter points (`parts` = kSubChords, each with its length l_m and acceleration
 *  a_mps2 as surface_segment gives it); parts = 1 otherwise, timed on the chord alone. */
struct SurfacePath {
  SurfaceSegment chord;
  int parts = 1;
  std::array<double, kSubChords> l_m{}, a_mps2{};
};
/** Whether the segment from (x0, y0) to (x1, y1), heights z0 and z1 at its ends, is timed on
 *  sub-chords: the ground departs from the chord by more than kBendToleranceM at a quarter point
 *  (surface_path's rule, without building the sub-chords). */
bool surface_bends(const Surface& ground, double z0_m, double z1_m, double x0, double y0, double x1,
                   double y1) noexcept;
/** The segment from (x0, y0) to (x1, y1) as the engine times it, p0 and p1 the ground at its
 *  ends (Surface::at), g and mu for the accelerations. */
SurfacePath surface_path(const Surface& ground, const SurfacePoint& p0, const SurfacePoint& p1,
                         double x0, double y0, double x1, double y1, double g_mps2,
                         double mu) noexcept;

/** A node's turn in 3-D, the inputs of the turn rules (turn_model.hpp): at B between A and C,
 *  with unit directions up (AB) and u (BC), s = n_B . (up x u) (the turn in the tangent plane at
 *  B: a change of pitch alone is no turn), c = up . u and chord2 = |C - A|^2. */
struct SurfaceTurn {
  double s = 0, c = 1, chord2 = 0;
};
[[gnu::always_inline]] inline SurfaceTurn surface_turn(double upx, double upy, double upz,
                                                       double ux, double uy, double uz,
                                                       const SurfacePoint& b, double dax,
                                                       double day, double daz) noexcept {
  const double cx = upy * uz - upz * uy, cy = upz * ux - upx * uz, cz = upx * uy - upy * ux;
  SurfaceTurn t;
  t.s = b.nx * cx + b.ny * cy + b.nz * cz;
  t.c = upx * ux + upy * uy + upz * uz;
  t.chord2 = dax * dax + day * day + daz * daz;
  return t;
}

/** What a node does to the speed on a terrain course: the course's turn rule fed with the 3-D
 *  turn, the carve rule's load with the ground's normal at the node (g nz for g cos(alpha)). */
struct SurfaceTurnRules {
  TurnModelKind kind = TurnModelKind::kPenalty;
  bool no_elimination = false;
  TurnPenalty penalty;
  RadiusRule radius;
  CarveRule carve;
  double g_mps2 = 9.81;
  /** Speed leaving the node from `cv` = carry V arriving. */
  double entry_speed(double cv, const SurfaceTurn& t, double nz_b) const noexcept;
};

}  // namespace optiline::ski
