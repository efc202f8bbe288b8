// The strips of the course plate: a long course cut into stretches of the fall line, each at
// true scale (ski_plate_parts.hpp).
#include "render/ski_plate_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/terrain_map.hpp"

namespace optiline::render::ski_parts {

void stroke_speed_line(cairo_t* cr, const Axes& a, const std::vector<SkiNode>& line, double v_min,
                       double v_max, double width, bool dashed) {
  if (line.size() < 2) return;
  // A casing under the coloured line separates it from the mesh and the other line.
  SavedState saved(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double px = a.px(line[i].y), py = a.py(line[i].x);
    if (i == 0)
      cairo_move_to(cr, px, py);
    else
      cairo_line_to(cr, px, py);
  }
  if (dashed) {
    set_color(cr, palette::kPaper, 0.95);
    cairo_set_line_width(cr, width + 2.5);
  } else {
    set_color(cr, palette::kInk, 0.9);
    cairo_set_line_width(cr, width + 2.2);
  }
  cairo_stroke(cr);
  if (dashed) {
    const double dash[] = {7, 5};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  }
  cairo_set_line_width(cr, width);
  const double span = v_max > v_min ? v_max - v_min : 1;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    // Leaving node i at its (penalised) speed, arriving at i + 1 before its penalty.
    const double v = 0.5 * (line[i].v_mps + arrival_speed(line[i + 1])) * kKmhPerMps;
    set_color(cr, colormap((v - v_min) / span));
    cairo_move_to(cr, a.px(line[i].y), a.py(line[i].x));
    cairo_line_to(cr, a.px(line[i + 1].y), a.py(line[i + 1].x));
    cairo_stroke(cr);
  }
}

/** Splits the course into 1-4 strips stacked vertically, choosing the count that gives the
 *  largest true-scale drawing, so a long course keeps 128 mesh columns legible. */
std::vector<Strip> layout_strips(const SkiResult& r, const Frame& area, double below_px) {
  const auto& c = r.course;
  double y_lo = std::min(c.start_y, c.finish_y), y_hi = std::max(c.start_y, c.finish_y);
  for (const auto& row : r.mesh.row_list) {
    y_lo = std::min(y_lo, row.y);
    y_hi = std::max(y_hi, row.y);
  }
  double x_lo = c.corridor_x_min, x_hi = c.corridor_x_max;
  if (!(x_hi > x_lo)) {
    x_lo -= 5;
    x_hi += 5;
  }
  const double y_pad = std::max(1.0, 0.015 * (y_hi - y_lo));
  const double x_pad = std::max(0.8, 0.04 * (x_hi - x_lo));
  y_lo -= y_pad;
  y_hi += y_pad;
  x_lo -= x_pad;
  x_hi += x_pad;
  const double gap = 58;  // room for the tick labels between strips
  int best_n = 1;
  double best_scale = 0;
  for (int n = 1; n <= 4; ++n) {
    const double len = (y_hi - y_lo) / n;
    const double scale =
        std::min(area.w / len, (area.h - below_px - gap * (n - 1)) / (n * (x_hi - x_lo)));
    if (scale > best_scale * 1.25) {  // only split when it clearly helps
      best_scale = scale;
      best_n = n;
    }
  }
  std::vector<Strip> strips;
  const double len = (y_hi - y_lo) / best_n;
  const double strip_h = (x_hi - x_lo) * best_scale;
  const double total_h = best_n * strip_h + (best_n - 1) * gap;
  // The strips and the key below them sit in the middle of the area, as one block.
  double top = area.y + std::max(0.0, (area.h - total_h - below_px) / 2);
  for (int i = 0; i < best_n; ++i) {
    Strip s;
    s.y_from = y_lo + i * len;
    s.y_to = s.y_from + len;
    s.axes.frame = {area.x, top, len * best_scale, strip_h};
    s.axes.x_min = s.y_from;
    s.axes.x_max = s.y_to;
    s.axes.y_min = x_lo;
    s.axes.y_max = x_hi;
    s.axes.y_down = true;
    strips.push_back(s);
    top += strip_h + gap;
  }
  return strips;
}

namespace {

/** The corridor (the skiable width) and every mesh node of the strip, small and light. */
void draw_corridor_and_mesh(cairo_t* cr, const SkiResult& r, const Strip& s) {
  const auto& c = r.course;
  const Axes& a = s.axes;
  // Corridor: the skiable width (on a terrain course the relief under it fills it).
  const double cy0 = a.py(c.corridor_x_min), cy1 = a.py(c.corridor_x_max);
  if (!r.terrain) {
    cairo_rectangle(cr, a.frame.x, cy0, a.frame.w, cy1 - cy0);
    set_color(cr, palette::kCorridor);
    cairo_fill(cr);
  }
  set_color(cr, palette::kCorridorEdge);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, a.frame.x, cy0);
  cairo_line_to(cr, a.frame.x + a.frame.w, cy0);
  cairo_move_to(cr, a.frame.x, cy1);
  cairo_line_to(cr, a.frame.x + a.frame.w, cy1);
  cairo_stroke(cr);
  // Every mesh node, small and light so that 128 columns read as a texture, not a blot.
  set_color(cr, palette::kMeshNode, 0.55);
  const double spacing_px = r.mesh.columns > 1 ? std::abs(cy1 - cy0) / (r.mesh.columns - 1) : 10.0;
  const double dot_r = std::clamp(spacing_px * 0.28, 0.55, 1.6);
  for (const auto& row : r.mesh.row_list) {
    if (row.y < s.y_from - 1 || row.y > s.y_to + 1) continue;
    const double px = a.px(row.y);
    for (int j = 0; j < row.nodes; ++j) {
      const double x =
          row.nodes == 1 ? row.x_min : row.x_min + (row.x_max - row.x_min) * j / (row.nodes - 1);
      cairo_rectangle(cr, px - dot_r, a.py(x) - dot_r, 2 * dot_r, 2 * dot_r);
    }
  }
  cairo_fill(cr);
}

/** The gate lines: where the mesh lets the line cross each gate. */
void draw_gate_lines(cairo_t* cr, const Axes& a, const model::SkiCourseEcho& c) {
  for (const auto& g : c.gates) {
    const Rgb pc = pole_color(g.pass);
    set_color(cr, pc, 0.28);
    cairo_set_line_width(cr, 7);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_move_to(cr, a.px(g.y), a.py(g.line_x_min));
    cairo_line_to(cr, a.px(g.y), a.py(g.line_x_max));
    cairo_stroke(cr);
  }
}

/** The finish line, chequered (a dot when the finish is a point). */
void draw_finish_line(cairo_t* cr, const Axes& a, const model::SkiCourseEcho& c) {
  const double fx = a.px(c.finish_y);
  const double f0 = a.py(c.finish_x_min), f1 = a.py(c.finish_x_max);
  const int n = std::max(2, static_cast<int>(std::abs(f1 - f0) / 6));
  for (int i = 0; i < n; ++i) {
    const double yy0 = f0 + (f1 - f0) * i / n, yy1 = f0 + (f1 - f0) * (i + 1) / n;
    cairo_rectangle(cr, fx - 3, std::min(yy0, yy1), 3, std::abs(yy1 - yy0));
    set_color(cr, i % 2 ? palette::kInk : palette::kPaper);
    cairo_fill(cr);
    cairo_rectangle(cr, fx, std::min(yy0, yy1), 3, std::abs(yy1 - yy0));
    set_color(cr, i % 2 ? palette::kPaper : palette::kInk);
    cairo_fill(cr);
  }
  if (n > 0 && std::abs(f1 - f0) < 1) {
    cairo_arc(cr, fx, f0, 5, 0, 2 * M_PI);
    set_color(cr, palette::kInk);
    cairo_fill(cr);
  }
}

/** Poles on top, with gate number and split time on the side away from the line, placed inside
 *  the strip by the label placer (off the other labels, poles and both lines); rings where the
 *  line skids, with what the skid cost. */
void draw_poles_and_labels(cairo_t* cr, const SkiResult& r, const Strip& s,
                           const std::vector<Box>& reserved) {
  const auto& c = r.course;
  const Axes& a = s.axes;
  LabelPlacer labels(cr, a.frame);
  for (const Box& b : reserved) labels.reserve(b);
  for (const auto* line : {&r.line, &r.no_elimination.line}) {
    std::vector<double> xs, ys;
    for (const auto& n : *line) xs.push_back(a.px(n.y)), ys.push_back(a.py(n.x));
    labels.avoid_line(xs, ys, 2);
  }
  for (std::size_t gi = 0; gi < c.gates.size(); ++gi) {
    const auto& g = c.gates[gi];
    if (g.y < s.y_from || g.y >= s.y_to) continue;
    const double px = a.px(g.y), py = a.py(g.x);
    draw_marker(cr, px, py, {pole_color(g.pass), LegendMark::kDot, 5.5});
    labels.reserve_marker(px, py, 6);
  }
  // A ring on the line where it turns tighter than the ski carves, near each gate that skids.
  for (const auto& turn : r.carving.gates) {
    const SkiNode* n = node_at_y(r.line, turn.y_m);
    if (!skids(turn) || !n || n->y < s.y_from || n->y >= s.y_to) continue;
    draw_marker(cr, a.px(n->y), a.py(n->x), kSkidMark);
    labels.reserve_marker(a.px(n->y), a.py(n->x), kSkidMark.width + 2);
  }
  for (std::size_t gi = 0; gi < c.gates.size(); ++gi) {
    const auto& g = c.gates[gi];
    if (g.y < s.y_from || g.y >= s.y_to) continue;
    // "right" pass: the line is at larger x, drawn lower on the canvas, so label above.
    std::string label = "G" + std::to_string(gi + 1);
    for (const auto& sp : r.splits) {
      if (sp.gate == static_cast<int>(gi)) label += "  " + format_fixed(sp.t_s, 2) + " s";
    }
    labels.add(label, {11.5, true, pole_color(g.pass)}, a.px(g.y), a.py(g.x), 9,
               g.pass == model::SkiGatePass::kLeft ? LabelPlacer::kSouth : LabelPlacer::kNorth);
    // What the model's skid near this gate cost (its ring marks where the line skids); no
    // label where the model carves.
    for (const auto& gt : r.carving.gates) {
      if (gt.gate != static_cast<int>(gi) || !skids(gt) || !gt.skid_loss_mps) continue;
      labels.add("skids -" + format_fixed(*gt.skid_loss_mps, 1) + " m/s",
                 {10.5, true, palette::kBest}, a.px(g.y), a.py(g.x), 24,
                 g.pass == model::SkiGatePass::kLeft ? LabelPlacer::kSouth : LabelPlacer::kNorth);
    }
  }
  labels.draw();
}

/** Both lines on the strip's canvas (for the contour labels to keep off). */
std::vector<CanvasLine> lines_on(const Axes& a, const SkiResult& r) {
  std::vector<CanvasLine> out;
  for (const auto* line : {&r.line, &r.no_elimination.line}) {
    CanvasLine l;
    for (const auto& n : *line) l.xs.push_back(a.px(n.y)), l.ys.push_back(a.py(n.x));
    out.push_back(std::move(l));
  }
  return out;
}

/** The poles, the start and the finish line with their labels' room (for the contour labels to
 *  keep off). */
std::vector<CanvasLine> marks_on(const Axes& a, const SkiResult& r) {
  const auto& c = r.course;
  std::vector<CanvasLine> out;
  for (const auto& g : c.gates) {
    const double px = a.px(g.y), py = a.py(g.x);
    out.push_back({{px - 30, px + 30}, {py - 16, py + 16}});  // the pole and its gate label
    out.push_back({{px - 30, px + 30}, {py + 16, py - 16}});
  }
  for (const auto& g : c.gates)
    out.push_back({{a.px(g.y), a.px(g.y)}, {a.py(g.line_x_min), a.py(g.line_x_max)}});
  out.push_back({{a.px(c.start_y)}, {a.py(c.start_x)}});
  out.push_back(
      {{a.px(c.finish_y), a.px(c.finish_y)}, {a.py(c.finish_x_min), a.py(c.finish_x_max)}});
  return out;
}

}  // namespace

void draw_strip(cairo_t* cr, const SkiResult& r, const Strip& s, bool last, double v_min,
                double v_max) {
  const auto& c = r.course;
  const Axes& a = s.axes;
  AxesStyle style;
  style.x_label = last ? "y: distance down the fall line (m)" : "";
  style.y_label = "x (m)";
  style.x_ticks = std::max(4, static_cast<int>(a.frame.w / 90));
  style.y_ticks = std::max(2, static_cast<int>(a.frame.h / 45));
  draw_axes(cr, a, style);
  TerrainLayer terrain;
  {
    ClipTo clip(cr, a.frame);
    if (r.terrain)
      terrain = draw_terrain_top_view(cr, a, *r.terrain, lines_on(a, r), marks_on(a, r));
    draw_corridor_and_mesh(cr, r, s);
    draw_gate_lines(cr, a, c);
    draw_finish_line(cr, a, c);
    draw_contour_labels(cr, terrain);
    stroke_speed_line(cr, a, r.no_elimination.line, v_min, v_max, 2.4, true);
    stroke_speed_line(cr, a, r.line, v_min, v_max, 3.6, false);
    draw_marker(cr, a.px(c.start_y), a.py(c.start_x), kStartMark);
  }
  draw_poles_and_labels(cr, r, s, terrain.boxes());
}

}  // namespace optiline::render::ski_parts
