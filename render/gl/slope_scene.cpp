#include "render/gl/slope_scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/gl/plate_3d.hpp"
#include "render/run_plates.hpp"
#include "render/ski_plates.hpp"
#include "render/terrain_map.hpp"

namespace optiline::render {
namespace {

using gl::kHeaderPx;
using gl::kSupersample;
using gl::Vec3;

/** The plate's canvas, px. */
constexpr int kPlateW = 1400, kPlateH = 820;

/** Course coordinates (x across, y down the fall line, m) to world (z up): on the slope plane
 *  (y along the slope), or on a terrain course over the ground (x, y horizontal, z the grid's
 *  height). */
struct SlopeFrame {
  double sin_a = 0, cos_a = 1;
  const model::SkiTerrainGrid* grid = nullptr;  ///< the ground (terrain courses)
  /** The frame of a course's slope (its angle clamped to [0, 89] degrees), or its terrain. */
  static SlopeFrame of(const model::SkiResult& r) {
    const double alpha = std::clamp(r.course.slope_deg, 0.0, 89.0) * M_PI / 180;
    return {std::sin(alpha), std::cos(alpha),
            r.terrain && grid_usable(*r.terrain) ? &*r.terrain : nullptr};
  }
  Vec3 at(double x, double y, double lift = 0) const {
    // Over the ground the lift is vertical, with a margin for the grid's triangles, which lie a
    // few cm off the bilinear surface where it bends.
    if (grid) return {x, y, grid_height(*grid, x, y) + 0.08 + 2 * lift};
    // The slope normal is (0, sin a, cos a); lifting along it keeps overlays off the snow.
    return {x, y * cos_a + lift * sin_a, -y * sin_a + lift * cos_a};
  }
  /** The ground itself (no lift). */
  Vec3 ground(double x, double y) const {
    return grid ? Vec3{x, y, grid_height(*grid, x, y)} : at(x, y);
  }
};

/** A terrain course's ground: the grid as shaded-relief triangles (the course plate's colours),
 *  its sides down to `base_z`, and the contours on it, index contours heavier. */
void draw_terrain_ground(const model::SkiTerrainGrid& g, double base_z) {
  const HeightRange range = height_range(g);
  const double span = range.hi_m > range.lo_m ? range.hi_m - range.lo_m : 1;
  auto node = [&g](int c, int r) {
    return Vec3{g.x0_m + c * g.dx_m, g.y0_m + r * g.dy_m, node_height(g, c, r)};
  };
  auto vertex = [&](int c, int r) {
    const Vec3 p = node(c, r);
    gl::gl_color(relief_color((p.z - range.lo_m) / span, hillshade(g, c, r)));
    glVertex3d(p.x, p.y, p.z);
  };
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2, 2);
  for (int r = 0; r + 1 < g.rows; ++r) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int c = 0; c < g.cols; ++c) {
      vertex(c, r);
      vertex(c, r + 1);
    }
    glEnd();
  }
  // The sides: the ground's edge down to the base, as the plane's wedge has them.
  const Rgb side{0.93, 0.95, 0.99};
  auto wall = [&](int c0, int r0, int c1, int r1) {
    const Vec3 a = node(c0, r0), b = node(c1, r1);
    glBegin(GL_QUADS);
    gl::gl_color(side, gl::shade_for(gl::cross(Vec3{0, 0, -1}, b - a)));
    for (const Vec3& p : {a, b, Vec3{b.x, b.y, base_z}, Vec3{a.x, a.y, base_z}})
      glVertex3d(p.x, p.y, p.z);
    glEnd();
  };
  for (int c = 0; c + 1 < g.cols; ++c) wall(c, 0, c + 1, 0), wall(c + 1, g.rows - 1, c, g.rows - 1);
  for (int r = 0; r + 1 < g.rows; ++r) wall(g.cols - 1, r, g.cols - 1, r + 1), wall(0, r + 1, 0, r);
  glDisable(GL_POLYGON_OFFSET_FILL);
  const double interval = contour_interval(range.hi_m - range.lo_m);
  const auto lines = trace_contours(g, interval);
  for (const bool index : {false, true}) {
    glLineWidth((index ? 1.6f : 0.8f) * kSupersample);
    gl::gl_color(kContourInk, 1, index ? 0.9 : 0.55);
    for (const auto& l : lines) {
      if (l.index != index) continue;
      glBegin(GL_LINE_STRIP);
      for (std::size_t i = 0; i < l.xs.size(); ++i)
        glVertex3d(l.xs[i], l.ys[i], grid_height(g, l.xs[i], l.ys[i]) + 0.04);
      glEnd();
    }
  }
}

void ribbon(const SlopeFrame& f, const std::vector<model::SkiNode>& line, double half_w,
            double lift, double v_min, double v_max, bool dashed, const Rgb* solid) {
  if (line.size() < 2) return;
  const double span = v_max > v_min ? v_max - v_min : 1;
  double along = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const auto& a = line[i];
    const auto& b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    if (len <= 0) continue;
    const double nx = -dy / len * half_w, ny = dx / len * half_w;
    // Dashes of 2 m with 1.5 m gaps, cut within segments.
    const int pieces = dashed ? std::max(1, static_cast<int>(std::ceil(len / 0.5))) : 1;
    for (int p = 0; p < pieces; ++p) {
      const double t0 = static_cast<double>(p) / pieces, t1 = static_cast<double>(p + 1) / pieces;
      if (dashed && std::fmod(along + len * (t0 + t1) / 2, 3.5) > 2.0) continue;
      const double x0 = a.x + dx * t0, y0 = a.y + dy * t0, x1 = a.x + dx * t1, y1 = a.y + dy * t1;
      const double vb = arrival_speed(b);  // leave a at its speed, arrive at b before its turn
      const double v0 = a.v_mps + (vb - a.v_mps) * t0, v1 = a.v_mps + (vb - a.v_mps) * t1;
      const Rgb c0 = solid ? *solid : colormap((v0 - v_min) / span);
      const Rgb c1 = solid ? *solid : colormap((v1 - v_min) / span);
      glBegin(GL_QUADS);
      gl::gl_color(c0);
      Vec3 p0 = f.at(x0 - nx, y0 - ny, lift), p1 = f.at(x0 + nx, y0 + ny, lift);
      glVertex3d(p0.x, p0.y, p0.z);
      glVertex3d(p1.x, p1.y, p1.z);
      gl::gl_color(c1);
      Vec3 p2 = f.at(x1 + nx, y1 + ny, lift), p3 = f.at(x1 - nx, y1 - ny, lift);
      glVertex3d(p2.x, p2.y, p2.z);
      glVertex3d(p3.x, p3.y, p3.z);
      glEnd();
    }
    along += len;
  }
}

void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgb color) {
  const Vec3 n = gl::cross(b - a, d - a);
  gl::gl_color(color, gl::shade_for(n));
  glBegin(GL_QUADS);
  for (const Vec3& p : {a, b, c, d}) glVertex3d(p.x, p.y, p.z);
  glEnd();
}

/** The rendered view and the camera that made it (for label placement). */
struct SlopeView {
  Image image;
  gl::Camera camera;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  double v_min = 0, v_max = 0;  // the colour scale, m/s
};

/** A plane course's ground: the wedge (slope surface, the uphill end and both sides down to a
 *  level base), the snow grid and the corridor's edges. */
void draw_plane_ground(const SlopeFrame& f, const SlopeView& view, const model::SkiCourseEcho& c,
                       double base_z) {
  const Rgb snow{0.97, 0.98, 1.0}, side{0.93, 0.95, 0.99};
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2, 2);
  auto down = [&](double x, double y) { return Vec3{x, f.at(x, y).y, base_z}; };
  // Off-piste margins and the corridor as separate quads: overlapping coplanar quads z-fight.
  const Rgb off_piste{0.84, 0.87, 0.92};
  quad(f.at(view.x_lo, view.y_lo), f.at(c.corridor_x_min, view.y_lo),
       f.at(c.corridor_x_min, view.y_hi), f.at(view.x_lo, view.y_hi), off_piste);
  quad(f.at(c.corridor_x_max, view.y_lo), f.at(view.x_hi, view.y_lo), f.at(view.x_hi, view.y_hi),
       f.at(c.corridor_x_max, view.y_hi), off_piste);
  quad(f.at(c.corridor_x_min, view.y_lo), f.at(c.corridor_x_max, view.y_lo),
       f.at(c.corridor_x_max, view.y_hi), f.at(c.corridor_x_min, view.y_hi), snow);
  quad(down(view.x_lo, view.y_lo), down(view.x_hi, view.y_lo), f.at(view.x_hi, view.y_lo),
       f.at(view.x_lo, view.y_lo), side);
  quad(f.at(view.x_hi, view.y_lo), down(view.x_hi, view.y_lo), down(view.x_hi, view.y_hi),
       f.at(view.x_hi, view.y_hi), side);
  quad(f.at(view.x_lo, view.y_hi), down(view.x_lo, view.y_hi), down(view.x_lo, view.y_lo),
       f.at(view.x_lo, view.y_lo), side);
  glDisable(GL_POLYGON_OFFSET_FILL);
  // Grid on the snow every 10 m down and 5 m across: depth cues and a scale.
  glLineWidth(1.0f * kSupersample);
  glBegin(GL_LINES);
  gl::gl_color({0.62, 0.68, 0.78}, 1, 0.55);
  for (double y = std::ceil(view.y_lo / 10) * 10; y <= view.y_hi; y += 10) {
    const Vec3 a = f.at(view.x_lo, y, 0.01), b = f.at(view.x_hi, y, 0.01);
    glVertex3d(a.x, a.y, a.z);
    glVertex3d(b.x, b.y, b.z);
  }
  for (double x = std::ceil(view.x_lo / 5) * 5; x <= view.x_hi; x += 5) {
    const Vec3 a = f.at(x, view.y_lo, 0.01), b = f.at(x, view.y_hi, 0.01);
    glVertex3d(a.x, a.y, a.z);
    glVertex3d(b.x, b.y, b.z);
  }
  glEnd();
  glLineWidth(2.0f * kSupersample);
  glBegin(GL_LINES);
  gl::gl_color({0.30, 0.42, 0.62});
  for (double x : {c.corridor_x_min, c.corridor_x_max}) {
    const Vec3 a = f.at(x, view.y_lo, 0.02), b = f.at(x, view.y_hi, 0.02);
    glVertex3d(a.x, a.y, a.z);
    glVertex3d(b.x, b.y, b.z);
  }
  glEnd();
}

/* Kept as one piece: one OpenGL context's draw sequence; the camera, light and matrices set at its
 * top hold, as GL state, for every draw call after them, in that order. */
SlopeView render_view(const model::SkiResult& r, int w, int h) {
  const auto& c = r.course;
  const SlopeFrame f = SlopeFrame::of(r);
  SlopeView view;
  // The course plate's colour scale (km/h), in the m/s the ribbons are coloured by.
  const SpeedScale scale_kmh = speed_scale(r);
  view.v_min = scale_kmh.lo_kmh / 3.6;
  view.v_max = scale_kmh.hi_kmh / 3.6;
  const double v_min = view.v_min, v_max = view.v_max;
  const double width_m = std::max(1.0, c.corridor_x_max - c.corridor_x_min);
  const double len_m = std::max(1.0, std::abs(c.finish_y - c.start_y));
  const double margin = std::max(2.0, 0.12 * width_m);
  view.x_lo = c.corridor_x_min - margin;
  view.x_hi = c.corridor_x_max + margin;
  view.y_lo = std::min(c.start_y, c.finish_y) - 0.03 * len_m - 2;
  view.y_hi = std::max(c.start_y, c.finish_y) + 0.03 * len_m + 2;
  const double thickness = 0.02 * len_m + 2;
  double base_z = f.at(0, view.y_hi).z - thickness;
  if (f.grid) {  // the ground's extent: the corridor from the start to the finish
    const auto& g = *f.grid;
    view.x_lo = g.x0_m;
    view.x_hi = g.x0_m + (g.cols - 1) * g.dx_m;
    view.y_lo = g.y0_m;
    view.y_hi = g.y0_m + (g.rows - 1) * g.dy_m;
    base_z = height_range(g).lo_m - thickness;
  }
  std::vector<Vec3> fit;
  for (double x : {view.x_lo, view.x_hi}) {
    for (double y : {view.y_lo, view.y_hi}) {
      fit.push_back(f.ground(x, y));
      fit.push_back({x, f.ground(x, y).y, base_z});
    }
  }
  const Vec3 target = f.ground(0.5 * (view.x_lo + view.x_hi), 0.5 * (view.y_lo + view.y_hi));
  // From the skier's right, a little downhill and above: the fall line runs left to right across
  // the wide canvas and the wedge's side shows the true inclination.
  view.camera = gl::fit_camera(target, {1.0, 0.30, 0.80}, {0, 0, 1}, 28, w, h, fit, 0.03);
  const auto ctx = gl::begin_scene(view.camera);
  if (f.grid)
    draw_terrain_ground(*f.grid, base_z);
  else
    draw_plane_ground(f, view, c, base_z);
  // Gate lines as translucent bands on the snow (over the ground in pieces of at most 1 m).
  for (const auto& g : c.gates) {
    const Rgb pc = pole_color(g.pass);
    const int pieces =
        f.grid ? std::max(1, static_cast<int>(std::ceil(g.line_x_max - g.line_x_min))) : 1;
    glBegin(GL_QUADS);
    gl::gl_color(pc, 1, 0.25);
    for (int p = 0; p < pieces; ++p) {
      const double xa = g.line_x_min + (g.line_x_max - g.line_x_min) * p / pieces;
      const double xb = g.line_x_min + (g.line_x_max - g.line_x_min) * (p + 1) / pieces;
      for (const Vec3& v : {f.at(xa, g.y - 0.35, 0.03), f.at(xb, g.y - 0.35, 0.03),
                            f.at(xb, g.y + 0.35, 0.03), f.at(xa, g.y + 0.35, 0.03)}) {
        glVertex3d(v.x, v.y, v.z);
      }
    }
    glEnd();
  }
  // Finish: a chequered band.
  {
    const double fx0 = c.finish_x_min, fx1 = c.finish_x_max;
    const int n = std::max(2, static_cast<int>((fx1 - fx0) / 0.6));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < 2; ++j) {
        const double xa = fx0 + (fx1 - fx0) * i / n, xb = fx0 + (fx1 - fx0) * (i + 1) / n;
        const double ya = c.finish_y + (j - 1) * 0.6, yb = ya + 0.6;
        glBegin(GL_QUADS);
        gl::gl_color((i + j) % 2 ? Rgb{1, 1, 1} : palette::kInk);
        for (const Vec3& p :
             {f.at(xa, ya, 0.03), f.at(xb, ya, 0.03), f.at(xb, yb, 0.03), f.at(xa, yb, 0.03)}) {
          glVertex3d(p.x, p.y, p.z);
        }
        glEnd();
      }
    }
  }
  // Lines: casing first, then the speed colours on top.
  const Rgb casing = palette::kInk;
  const double scale = std::max(1.0, len_m / 150);  // keep lines visible on long courses
  ribbon(f, r.no_elimination.line, 0.22 * scale, 0.05, v_min, v_max, true, nullptr);
  ribbon(f, r.line, 0.50 * scale, 0.07, v_min, v_max, false, &casing);
  ribbon(f, r.line, 0.36 * scale, 0.09, v_min, v_max, false, nullptr);
  // Athletes' runs, each in its colour, just above the lines.
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    std::vector<model::SkiNode> path;
    for (const auto& p : r.runs[i].track) path.push_back({p.x, p.y, p.t_s, p.v_mps, 0, 0, p.v_mps});
    const Rgb color = run_color(i);
    ribbon(f, path, 0.20 * scale, 0.11, v_min, v_max, false, &color);
  }
  // Poles with a small panel on the side away from the line.
  for (const auto& g : c.gates) {
    const Rgb pc = pole_color(g.pass);
    const Vec3 base = f.ground(g.x, g.y);
    const double ph = 2.2 * scale;
    gl::draw_pole(base, ph, 0.14 * scale, pc);
    const double dir =
        g.pass == model::SkiGatePass::kLeft ? 1 : -1;  // the panel hangs outside the passing side
    quad({base.x, base.y, base.z + ph}, {base.x + dir * 0.9 * scale, base.y, base.z + ph},
         {base.x + dir * 0.9 * scale, base.y, base.z + ph * 0.6},
         {base.x, base.y, base.z + ph * 0.6}, pc);
  }
  const Vec3 start = f.ground(c.start_x, c.start_y);
  gl::draw_pole(start, 1.4 * scale, 0.3 * scale, palette::kGood);
  view.image = gl::finish_scene(*ctx);
  return view;
}

void draw_slope(cairo_t* cr, const model::SkiResult& r, const SlopeView& view, int w, int h) {
  const std::string corridor =
      format_fixed(r.course.corridor_x_max - r.course.corridor_x_min, 0) + " m wide";
  double interval = 0;
  if (r.terrain) {
    const HeightRange range = height_range(*r.terrain);
    interval = contour_interval(range.hi_m - range.lo_m);
  }
  std::string sub =
      r.terrain
          ? "terrain at true scale (mean grade " + format_fixed(r.course.slope_deg, 1) +
                "°): shaded relief with contours, seen from the skier's right; corridor " + corridor
          : "slope " + format_fixed(r.course.slope_deg, 1) +
                "° drawn at true inclination, seen "
                "from the skier's right; corridor " +
                corridor + "; snow grid 10 m × 5 m";
  draw_plate_header(cr, w, h, "3-D view of the slope: " + r.course.name, sub);
  // Labels where GL drew the pole tops (a gate number with no free room is left out).
  LabelPlacer labels(cr, gl::paint_scene(cr, view.image, w, h));
  const SlopeFrame f = SlopeFrame::of(r);
  for (std::size_t gi = 0; gi < r.course.gates.size(); ++gi) {
    const auto& g = r.course.gates[gi];
    const Vec3 top =
        f.ground(g.x, g.y) +
        Vec3{0, 0, 2.5 * std::max(1.0, std::abs(r.course.finish_y - r.course.start_y) / 150)};
    double px = 0, py = 0;
    if (view.camera.project(top, px, py)) {
      labels.add("G" + std::to_string(gi + 1), {11, true, pole_color(g.pass)}, px, py + kHeaderPx,
                 4, LabelPlacer::kNorth, true);
    }
  }
  labels.draw();
  const double sx = gl::side_panel_x(w);
  const SpeedScale scale_kmh = speed_scale(r);
  draw_colorbar(cr, {sx + 8, 120, 18, 200}, scale_kmh.lo_kmh, scale_kmh.hi_kmh, "speed (km/h)");
  std::vector<LegendItem> items = {
      {"optimal line", palette::kInk, LegendMark::kGradientCased, 4},
      {"ideal line ignoring turn losses", palette::kMuted, LegendMark::kGradientDashed, 2.4},
      {"pole, pass left", palette::kLeftPole, LegendMark::kDot, 5},
      {"pole, pass right", palette::kRightPole, LegendMark::kDot, 5},
      {"start", palette::kGood, LegendMark::kDot, 5},
  };
  for (std::size_t i = 0; i < r.runs.size(); ++i)
    items.push_back({model::run_label(r.runs[i]), run_color(i), LegendMark::kLine, 3});
  if (r.terrain) {
    items.push_back({"contour, every " + format_fixed(interval, interval < 1 ? 1 : 0) + " m",
                     kContourInk, LegendMark::kLine, 1});
    items.push_back({"index contour, every " + format_fixed(5 * interval, 0) + " m", kContourInk,
                     LegendMark::kLine, 2});
  }
  draw_legend(cr, sx, 350, items);
  draw_text(cr, sx, 350 + legend_size(cr, items).h + 22, "ideal line: a lower bound, not skiable",
            {11.5, false, palette::kMuted});
}

}  // namespace

Plate slope_3d_plate(std::shared_ptr<const model::SkiResult> result, const std::string& id) {
  return gl::cached_scene_plate<SlopeView>(
      id, "3-D view of the slope",
      "The inclined slope at true angle with gates and both lines, coloured by speed "
      "(OSMesa off-screen rendering).",
      kPlateW, kPlateH, [result](int w, int h) { return render_view(*result, w, h); },
      [result](cairo_t* cr, const SlopeView& view) {
        draw_slope(cr, *result, view, kPlateW, kPlateH);
      });
}

}  // namespace optiline::render
