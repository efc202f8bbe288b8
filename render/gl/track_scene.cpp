#include "render/gl/track_scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "core/local_projection.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/gl/plate_3d.hpp"

namespace optiline::render {
namespace {

using core::LocalProjection;

using gl::kHeaderPx;
using gl::kSupersample;
using gl::Vec3;

/** The plate's canvas, px. */
constexpr int kTrackPlateW = 1400, kTrackPlateH = 860;

/** Flight geometry in world units: km east, km north, exaggerated km up. */
struct TrackWorld {
  LocalProjection proj{0, 0};
  double ground_m = 0;      // altitude of the ground plane (lowest fix, rounded down), m
  double exaggeration = 1;  // vertical scale factor
  double x_lo = -1, x_hi = 1, y_lo = -1, y_hi = 1;  // ground plane extent, km
  double alt_lo = 0, alt_hi = 1;                    // colour range, m
  Vec3 at(double lat, double lon, double alt_m) const {
    double x = 0, y = 0;
    proj.forward(lat, lon, x, y);
    return {x, y, (alt_m - ground_m) / 1000 * exaggeration};
  }
};

TrackWorld make_world(const model::XcScore& s) {
  TrackWorld w;
  const auto& t = s.track;
  w.proj = LocalProjection::centred_on(t.lat, t.lon);
  const std::size_t n = std::min(t.lat.size(), t.lon.size());
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, a0 = 1e300, a1 = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    double x = 0, y = 0;
    w.proj.forward(t.lat[i], t.lon[i], x, y);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    if (i < t.alt_m.size()) a0 = std::min(a0, t.alt_m[i]), a1 = std::max(a1, t.alt_m[i]);
  }
  if (x0 > x1) x0 = y0 = -1, x1 = y1 = 1;
  if (a0 > a1) a0 = 0, a1 = 1000;
  const double extent = std::max({x1 - x0, y1 - y0, 1.0});
  const double pad = 0.06 * extent;
  w.x_lo = x0 - pad, w.x_hi = x1 + pad, w.y_lo = y0 - pad, w.y_hi = y1 + pad;
  w.ground_m = std::floor(a0 / 100) * 100;
  w.alt_lo = a0, w.alt_hi = a1;
  nice_range(w.alt_lo, w.alt_hi, 5);
  // Make the height about a fifth of the width, with a round exaggeration factor.
  const double rise_km = std::max(0.05, (a1 - w.ground_m) / 1000);
  const double want = 0.25 * extent / rise_km;
  w.exaggeration = 1;
  for (double e : {1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0}) {
    if (e <= want) w.exaggeration = e;
  }
  return w;
}

double grid_step_km(double extent) {
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (extent / s <= 12) return s;
  }
  return 200;
}

struct TrackView {
  Image image;
  gl::Camera camera;
  TrackWorld world;
};

void vtx(Vec3 p) { glVertex3d(p.x, p.y, p.z); }

/* Kept as one piece: one OpenGL context's draw sequence; the camera, light and matrices set at its
 * top hold, as GL state, for every draw call after them, in that order. */
TrackView render_view(const model::XcScore& s, int w, int h) {
  TrackView view;
  view.world = make_world(s);
  const TrackWorld& W = view.world;
  const auto& t = s.track;
  const std::size_t n = std::min({t.lat.size(), t.lon.size(), t.alt_m.size()});
  std::vector<Vec3> fit = {
      {W.x_lo, W.y_lo, 0}, {W.x_hi, W.y_lo, 0}, {W.x_hi, W.y_hi, 0}, {W.x_lo, W.y_hi, 0}};
  for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, n / 400)) {
    fit.push_back(W.at(t.lat[i], t.lon[i], t.alt_m[i]));
  }
  const Vec3 target{0.5 * (W.x_lo + W.x_hi), 0.5 * (W.y_lo + W.y_hi),
                    0.25 * (W.alt_hi - W.ground_m) / 1000 * W.exaggeration};
  view.camera = gl::fit_camera(target, {-0.55, -1.0, 0.62}, {0, 0, 1}, 30, w, h, fit, 0.04);
  const auto ctx = gl::begin_scene(view.camera);
  // Ground plane and its kilometre grid.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2, 2);
  glBegin(GL_QUADS);
  gl::gl_color({0.93, 0.95, 0.92});
  vtx({W.x_lo, W.y_lo, 0});
  vtx({W.x_hi, W.y_lo, 0});
  vtx({W.x_hi, W.y_hi, 0});
  vtx({W.x_lo, W.y_hi, 0});
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  const double step = grid_step_km(std::max(W.x_hi - W.x_lo, W.y_hi - W.y_lo));
  glLineWidth(1.0f * kSupersample);
  glBegin(GL_LINES);
  gl::gl_color({0.70, 0.75, 0.70});
  for (double x = std::ceil(W.x_lo / step) * step; x <= W.x_hi; x += step) {
    vtx({x, W.y_lo, 0});
    vtx({x, W.y_hi, 0});
  }
  for (double y = std::ceil(W.y_lo / step) * step; y <= W.y_hi; y += step) {
    vtx({W.x_lo, y, 0});
    vtx({W.x_hi, y, 0});
  }
  glEnd();
  // Shadow of the track on the ground.
  glLineWidth(1.2f * kSupersample);
  glBegin(GL_LINE_STRIP);
  gl::gl_color({0.55, 0.58, 0.55}, 1, 0.8);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p = W.at(t.lat[i], t.lon[i], t.alt_m[i]);
    vtx({p.x, p.y, 0.002});
  }
  glEnd();
  // The best solution on the ground, poles up to the turnpoint altitudes.
  const auto& b = s.best;
  if (b.found) {
    std::vector<const model::XcPoint*> pts;
    const bool tri = b.kind == model::XcFlightKind::kTriangle;
    if (!tri && !b.endpoints.empty()) pts.push_back(&b.endpoints.front());
    for (const auto& p : b.turnpoints) pts.push_back(&p);
    if (!tri && b.endpoints.size() > 1) pts.push_back(&b.endpoints.back());
    if (tri && !b.turnpoints.empty()) pts.push_back(&b.turnpoints.front());
    glLineWidth(3.0f * kSupersample);
    glBegin(GL_LINES);
    gl::gl_color(palette::kBest);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Vec3 p = W.at(pts[i]->lat, pts[i]->lon, W.ground_m);
      Vec3 q = W.at(pts[i + 1]->lat, pts[i + 1]->lon, W.ground_m);
      vtx({p.x, p.y, 0.004});
      vtx({q.x, q.y, 0.004});
    }
    if (b.closing.size() >= 2) {
      gl::gl_color(palette::kAccent);
      Vec3 p = W.at(b.closing[0].lat, b.closing[0].lon, W.ground_m);
      Vec3 q = W.at(b.closing[1].lat, b.closing[1].lon, W.ground_m);
      vtx({p.x, p.y, 0.004});
      vtx({q.x, q.y, 0.004});
    }
    glEnd();
    const double radius = 0.0035 * std::max(W.x_hi - W.x_lo, W.y_hi - W.y_lo);
    for (const auto& p : b.turnpoints) {
      const Vec3 top = W.at(p.lat, p.lon, p.alt_m);
      gl::draw_pole({top.x, top.y, 0}, std::max(0.0, top.z), radius, palette::kBest);
    }
  }
  // The track, coloured by altitude.
  const double span = W.alt_hi > W.alt_lo ? W.alt_hi - W.alt_lo : 1;
  glLineWidth(2.2f * kSupersample);
  glBegin(GL_LINE_STRIP);
  for (std::size_t i = 0; i < n; ++i) {
    gl::gl_color(colormap((t.alt_m[i] - W.alt_lo) / span));
    vtx(W.at(t.lat[i], t.lon[i], t.alt_m[i]));
  }
  glEnd();
  // The curtain last, translucent, without depth writes so it never hides the track.
  glDepthMask(GL_FALSE);
  glBegin(GL_QUAD_STRIP);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p = W.at(t.lat[i], t.lon[i], t.alt_m[i]);
    gl::gl_color(colormap((t.alt_m[i] - W.alt_lo) / span), 1, 0.16);
    vtx({p.x, p.y, 0});
    vtx(p);
  }
  glEnd();
  glDepthMask(GL_TRUE);
  view.image = gl::finish_scene(*ctx);
  return view;
}

void draw_track_plate(cairo_t* cr, const model::XcScore& s, const TrackView& view, int w, int h) {
  const TrackWorld& W = view.world;
  std::string who = s.pilot.empty() ? "unknown pilot" : s.pilot;
  if (!s.date.empty()) who += ", " + s.date;
  draw_plate_header(cr, w, h, "3-D view of the flight: " + who,
                    "seen from the south-west; vertical exaggeration ×" +
                        format_fixed(W.exaggeration, 0) + "; curtain down to " +
                        format_fixed(W.ground_m, 0) + " m (lowest fix, rounded); ground grid " +
                        format_fixed(grid_step_km(std::max(W.x_hi - W.x_lo, W.y_hi - W.y_lo)), 0) +
                        " km");
  LabelPlacer labels(cr, gl::paint_scene(cr, view.image, w, h));
  const auto& b = s.best;
  {
    // The projected track, so the turnpoint labels keep off it.
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < std::min(s.track.lat.size(), s.track.alt_m.size()); ++i) {
      double x = 0, y = 0;
      if (view.camera.project(W.at(s.track.lat[i], s.track.lon[i], s.track.alt_m[i]), x, y)) {
        xs.push_back(x), ys.push_back(y + kHeaderPx);
      }
    }
    labels.avoid_line(xs, ys, 1.5);
  }
  if (b.found) {
    for (std::size_t i = 0; i < b.turnpoints.size(); ++i) {
      const auto& p = b.turnpoints[i];
      double x = 0, y = 0;
      if (view.camera.project(W.at(p.lat, p.lon, p.alt_m), x, y)) {
        labels.add("TP" + std::to_string(i + 1) + " " + format_fixed(p.alt_m, 0) + " m",
                   {11.5, true, palette::kBest}, x, y + kHeaderPx, 8, LabelPlacer::kNorth);
      }
    }
  }
  labels.draw();
  // North arrow on the ground: from a point near the near corner, 1 grid step north.
  {
    const double step = grid_step_km(std::max(W.x_hi - W.x_lo, W.y_hi - W.y_lo));
    double ax = 0, ay = 0, bx = 0, by = 0;
    const Vec3 base{W.x_lo + 0.5 * step, W.y_lo + 0.3 * step, 0};  // the near (south-west) corner
    if (view.camera.project(base, ax, ay) && view.camera.project(base + Vec3{0, step, 0}, bx, by)) {
      ay += kHeaderPx, by += kHeaderPx;
      FurnitureScope furniture("north arrow");
      furniture.include(
          {std::min(ax, bx) - 6, std::min(ay, by) - 6, std::max(ax, bx) + 6, std::max(ay, by) + 6});
      set_color(cr, palette::kInk);
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, ax, ay);
      cairo_line_to(cr, bx, by);
      cairo_stroke(cr);
      const double dx = bx - ax, dy = by - ay, len = std::max(1e-6, std::hypot(dx, dy));
      const double ux = dx / len, uy = dy / len;
      cairo_move_to(cr, bx + ux * 6, by + uy * 6);
      cairo_line_to(cr, bx - uy * 6 - ux * 6, by + ux * 6 - uy * 6);
      cairo_line_to(cr, bx + uy * 6 - ux * 6, by - ux * 6 - uy * 6);
      cairo_close_path(cr);
      cairo_fill(cr);
      draw_text(cr, bx + ux * 16, by + uy * 16, "N", {13, true, palette::kInk}, HAlign::kCenter,
                VAlign::kMiddle);
    }
  }
  const double sx = gl::side_panel_x(w);
  draw_colorbar(cr, {sx + 8, 120, 18, 200}, W.alt_lo, W.alt_hi, "altitude (m)");
  draw_legend(cr, sx, 350,
              {{"track (by altitude)", palette::kTrack, LegendMark::kGradient, 3},
               {"curtain to the ground", {0.55, 0.68, 0.85}, LegendMark::kBox, 1},
               {"ground track", {0.55, 0.58, 0.55}, LegendMark::kLine, 1.2},
               {"scored legs (on the ground)", palette::kBest, LegendMark::kLine, 3},
               {"closing segment", palette::kAccent, LegendMark::kLine, 3},
               {"turnpoint pole", palette::kBest, LegendMark::kDot, 4}});
}

}  // namespace

Plate track_3d_plate(std::shared_ptr<const model::XcScore> score, const std::string& id) {
  return gl::cached_scene_plate<TrackView>(
      id, "3-D view of the flight",
      "The track in space with a curtain to the ground, the scored legs on the "
      "ground and turnpoint poles (OSMesa off-screen rendering).",
      kTrackPlateW, kTrackPlateH, [score](int w, int h) { return render_view(*score, w, h); },
      [score](cairo_t* cr, const TrackView& view) {
        draw_track_plate(cr, *score, view, kTrackPlateW, kTrackPlateH);
      });
}

}  // namespace optiline::render
