#include "render/gl/scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/cairo/cairo_handles.hpp"

namespace optiline::render::gl {

double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalize(Vec3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? a * (1 / n) : a;
}

Mat4 perspective(double fov_y_deg, double aspect, double z_near, double z_far) {
  const double f = 1.0 / std::tan(fov_y_deg * M_PI / 360.0);
  Mat4 m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (z_far + z_near) / (z_near - z_far);
  m[11] = -1;
  m[14] = 2 * z_far * z_near / (z_near - z_far);
  return m;
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalize(target - eye);
  const Vec3 s = normalize(cross(f, up));
  const Vec3 u = cross(s, f);
  Mat4 m{};
  m[0] = s.x, m[4] = s.y, m[8] = s.z;
  m[1] = u.x, m[5] = u.y, m[9] = u.z;
  m[2] = -f.x, m[6] = -f.y, m[10] = -f.z;
  m[12] = -dot(s, eye);
  m[13] = -dot(u, eye);
  m[14] = dot(f, eye);
  m[15] = 1;
  return m;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c) {
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  }
  return r;
}

bool Camera::project(Vec3 p, double& px, double& py) const {
  const Mat4 m = multiply(projection, view);
  const double v[4] = {p.x, p.y, p.z, 1};
  double o[4] = {0, 0, 0, 0};
  for (int row = 0; row < 4; ++row) {
    for (int k = 0; k < 4; ++k) o[row] += m[k * 4 + row] * v[k];
  }
  if (o[3] <= 1e-9) return false;
  px = (o[0] / o[3] * 0.5 + 0.5) * width;
  py = (1 - (o[1] / o[3] * 0.5 + 0.5)) * height;
  return true;
}

void Camera::load() const {
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
}

Camera fit_camera(Vec3 target, Vec3 from_dir, Vec3 up, double fov_y_deg, int width, int height,
                  const std::vector<Vec3>& fit, double margin) {
  const Vec3 dir = normalize(from_dir);
  double extent = 1;
  for (const auto& p : fit) extent = std::max(extent, std::sqrt(dot(p - target, p - target)));
  Camera cam;
  cam.width = width;
  cam.height = height;
  // Bisection on the distance: the smallest one at which everything fits.
  double lo = extent * 0.2, hi = extent * 20;
  for (int it = 0; it < 40; ++it) {
    const double d = 0.5 * (lo + hi);
    const Vec3 eye = target + dir * d;
    Camera c = cam;
    c.projection = perspective(fov_y_deg, static_cast<double>(width) / height, d * 0.02, d * 6);
    c.view = look_at(eye, target, up);
    bool ok = true;
    for (const auto& p : fit) {
      double x = 0, y = 0;
      if (!c.project(p, x, y) || x < margin * width || x > (1 - margin) * width ||
          y < margin * height || y > (1 - margin) * height) {
        ok = false;
        break;
      }
    }
    if (ok)
      hi = d;
    else
      lo = d;
  }
  const Vec3 eye = target + dir * hi;
  cam.projection = perspective(fov_y_deg, static_cast<double>(width) / height, hi * 0.02, hi * 6);
  cam.view = look_at(eye, target, up);
  return cam;
}

void gl_color(Rgb c, double shade, double alpha) {
  glColor4d(std::clamp(c.r * shade, 0.0, 1.0), std::clamp(c.g * shade, 0.0, 1.0),
            std::clamp(c.b * shade, 0.0, 1.0), alpha);
}

double shade_for(Vec3 n) {
  // Mostly from above and from the viewer's side: tops bright, the sides in view readable.
  const Vec3 light = normalize({0.50, -0.30, 0.80});
  return 0.62 + 0.38 * std::max(0.0, dot(normalize(n), light));
}

void draw_pole(Vec3 base, double height, double radius, Rgb color) {
  constexpr int kSides = 12;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    const Vec3 n{std::cos(a), std::sin(a), 0};
    gl_color(color, shade_for(n));
    glVertex3d(base.x + radius * n.x, base.y + radius * n.y, base.z);
    glVertex3d(base.x + radius * n.x, base.y + radius * n.y, base.z + height);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  gl_color(color, shade_for({0, 0, 1}));
  glVertex3d(base.x, base.y, base.z + height);
  for (int i = 0; i <= kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    glVertex3d(base.x + radius * std::cos(a), base.y + radius * std::sin(a), base.z + height);
  }
  glEnd();
}

}  // namespace optiline::render::gl
