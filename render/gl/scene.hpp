#pragma once
/** Small fixed-camera 3-D toolkit for the plates: vectors, matrices, projection of labels, and
 *  immediate-mode drawing helpers. The camera matrices are computed here (not by GLU) so that
 *  Cairo can place labels exactly where GL drew the points. */
#include <cairo.h>

#include <array>
#include <vector>

#include "render/cairo/draw.hpp"
#include "render/gl/offscreen_context.hpp"

namespace optiline::render::gl {

/** A 3-D vector (world units: metres for the slope, kilometres for flights). */
struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
/** Dot product. */
double dot(Vec3 a, Vec3 b);
/** Cross product. */
Vec3 cross(Vec3 a, Vec3 b);
/** Unit vector (zero stays zero). */
Vec3 normalize(Vec3 a);

/** Column-major 4x4 matrix, as OpenGL takes it. */
using Mat4 = std::array<double, 16>;

/** Perspective projection (vertical field of view in degrees). */
Mat4 perspective(double fov_y_deg, double aspect, double z_near, double z_far);
/** View matrix of a camera at `eye` looking at `target` with `up`. */
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);
/** a * b. */
Mat4 multiply(const Mat4& a, const Mat4& b);

/** A fixed camera: projection and view, and the viewport it maps to. */
struct Camera {
  Mat4 projection{}, view{};
  int width = 0, height = 0;  ///< viewport, px (final, after supersampling)
  /** Viewport pixel (top-left origin) of a world point; false when behind the camera. */
  bool project(Vec3 p, double& px, double& py) const;
  /** Loads the matrices into GL's fixed-function stacks. */
  void load() const;
};

/** Places a camera looking at `target` from direction `from_dir` (towards the eye), moving it
 *  away until every point of `fit` lies inside the viewport with `margin` (fraction) spare. */
Camera fit_camera(Vec3 target, Vec3 from_dir, Vec3 up, double fov_y_deg, int width, int height,
                  const std::vector<Vec3>& fit, double margin);

/** Sets the GL colour from an Rgb with a Lambert shade factor and alpha. */
void gl_color(Rgb c, double shade = 1.0, double alpha = 1.0);

/** Lambert shade for a face with normal n under the plates' fixed light (ambient 0.55). */
double shade_for(Vec3 n);

/** Draws a vertical cylinder (pole) from `base` up `height` with `radius`, shaded. */
void draw_pole(Vec3 base, double height, double radius, Rgb color);

}  // namespace optiline::render::gl
