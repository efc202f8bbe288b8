#include "render/ski_plates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/gl/slope_scene.hpp"
#include "render/run_plates.hpp"

namespace optiline::render {
namespace {

using model::SkiNode;
using model::SkiResult;

/** Course plate canvas, px. */
constexpr int kSkiCourseW = 1400, kSkiCourseH = 720;
/** Speed-and-time plate canvas, px. */
constexpr int kSkiSpeedW = 1400, kSkiSpeedH = 860;
/** Convergence plate canvas, px. */
constexpr int kSkiConvergenceW = 1400, kSkiConvergenceH = 640;

/** What the no-elimination line is, in words (the paper's term means nothing to a coach). */
constexpr const char* kIdealShort = "ideal line ignoring turn losses";
constexpr const char* kIdealNote = "ideal line ignoring turn losses: a lower bound, not skiable";

std::string seconds(const std::optional<double>& t) {
  return t ? format_fixed(*t, 2) + " s" : std::string("(none feasible)");
}

/** Speeds on ski plates are in km/h, as in the report's tables (coaches read km/h). */
constexpr double kKmhPerMps = 3.6;

/** The start of the course: a triangle pointing down the fall line, on the plate and in its
 *  legend. */
constexpr MarkStyle kStartMark{palette::kGood, LegendMark::kTriangleRight, 6};

/** Where the optimal line skids: a ring on the line, one legend entry for all of them. */
constexpr MarkStyle kSkidMark{palette::kInk, LegendMark::kRing, 8};

/** Whether the line skids at a gate: the model's verdict, decided here only (the carved-turn
 *  check of src/ski/README.md §Carved-turn check sets `carvable`). */
bool skids(const model::SkiGateTurn& turn) { return turn.radius_m && !turn.carvable; }

/** The optimal and the ideal line on the speed-and-time plate: the ideal drawn dashed and
 *  thinner on top, so it shows where the two coincide. */
constexpr MarkStyle kOptimalSeries{palette::kBest, LegendMark::kLine, 3.2};
constexpr MarkStyle kIdealSeries{palette::kReference, LegendMark::kDashed, 1.8};

std::string course_subtitle(const SkiResult& r) {
  const auto& c = r.course;
  std::string s = "slope " + format_fixed(c.slope_deg, 1) + "°, μ " + format_fixed(c.mu, 3) +
                  ", k " + format_fixed(c.k, 4) + " 1/m · mesh " + std::to_string(r.mesh.columns) +
                  " columns × " + std::to_string(r.mesh.rows) + " rows (" +
                  std::to_string(r.mesh.rows_between) + " between key rows) · optimal " +
                  seconds(r.time_s) + ", " + kIdealShort + " " + seconds(r.no_elimination.time_s);
  return s;
}

/** One strip of the course plate: a stretch of the fall line drawn at true scale. */
struct Strip {
  Axes axes;          // data x = course y (down the fall line), data y = course x (across)
  double y_from = 0;  // course y range of the strip, m
  double y_to = 0;
};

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
    set_color(cr, {1, 1, 1}, 0.95);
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
  {
    ClipTo clip(cr, a.frame);
    // Corridor: the skiable width.
    const double cy0 = a.py(c.corridor_x_min), cy1 = a.py(c.corridor_x_max);
    cairo_rectangle(cr, a.frame.x, cy0, a.frame.w, cy1 - cy0);
    set_color(cr, {0.91, 0.95, 1.0});
    cairo_fill(cr);
    set_color(cr, {0.45, 0.55, 0.70});
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, a.frame.x, cy0);
    cairo_line_to(cr, a.frame.x + a.frame.w, cy0);
    cairo_move_to(cr, a.frame.x, cy1);
    cairo_line_to(cr, a.frame.x + a.frame.w, cy1);
    cairo_stroke(cr);
    // Every mesh node, small and light so that 128 columns read as a texture, not a blot.
    set_color(cr, {0.38, 0.42, 0.50}, 0.55);
    const double spacing_px =
        r.mesh.columns > 1 ? std::abs(cy1 - cy0) / (r.mesh.columns - 1) : 10.0;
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
    // Gate lines: where the mesh lets the line cross each gate.
    for (const auto& g : c.gates) {
      const Rgb pc = pole_color(g.pass);
      set_color(cr, pc, 0.28);
      cairo_set_line_width(cr, 7);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_move_to(cr, a.px(g.y), a.py(g.line_x_min));
      cairo_line_to(cr, a.px(g.y), a.py(g.line_x_max));
      cairo_stroke(cr);
    }
    // Finish line, chequered.
    {
      const double fx = a.px(c.finish_y);
      const double f0 = a.py(c.finish_x_min), f1 = a.py(c.finish_x_max);
      const int n = std::max(2, static_cast<int>(std::abs(f1 - f0) / 6));
      for (int i = 0; i < n; ++i) {
        const double yy0 = f0 + (f1 - f0) * i / n, yy1 = f0 + (f1 - f0) * (i + 1) / n;
        cairo_rectangle(cr, fx - 3, std::min(yy0, yy1), 3, std::abs(yy1 - yy0));
        set_color(cr, i % 2 ? palette::kInk : Rgb{1, 1, 1});
        cairo_fill(cr);
        cairo_rectangle(cr, fx, std::min(yy0, yy1), 3, std::abs(yy1 - yy0));
        set_color(cr, i % 2 ? Rgb{1, 1, 1} : palette::kInk);
        cairo_fill(cr);
      }
      if (n > 0 && std::abs(f1 - f0) < 1) {
        cairo_arc(cr, fx, f0, 5, 0, 2 * M_PI);
        set_color(cr, palette::kInk);
        cairo_fill(cr);
      }
    }
    stroke_speed_line(cr, a, r.no_elimination.line, v_min, v_max, 2.4, true);
    stroke_speed_line(cr, a, r.line, v_min, v_max, 3.6, false);
    draw_marker(cr, a.px(c.start_y), a.py(c.start_x), kStartMark);
  }
  // Poles on top, with gate number and split time on the side away from the line, placed
  // inside the strip by the label placer (off the other labels, poles and both lines).
  LabelPlacer labels(cr, a.frame);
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

/** Course, corridor, gates, every mesh node and both lines coloured by speed. */
void draw_ski_course(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Course and mesh: " + r.course.name,
                    course_subtitle(r));
  const SpeedScale scale = speed_scale(r);
  const double v_min = scale.lo_kmh, v_max = scale.hi_kmh;
  // The course takes the full width; the key runs along the bottom.
  constexpr double kKeyH = 150;
  const Frame area{86, 92, width_px - 86.0 - 36, height_px - 92.0 - 20};
  const auto strips = layout_strips(r, area, kKeyH + 40);
  for (std::size_t i = 0; i < strips.size(); ++i) {
    draw_strip(cr, r, strips[i], i + 1 == strips.size(), v_min, v_max);
  }
  if (!r.time_s) {
    draw_label(cr, area.x + 20, area.y + 20, "No feasible line exists on this mesh",
               {15, true, palette::kBest}, HAlign::kLeft, VAlign::kTop);
  }
  const double key_y =
      std::min(height_px - kKeyH + 6, strips.back().axes.frame.y + strips.back().axes.frame.h + 66);
  draw_colorbar_h(cr, {area.x, key_y + 22, 300, 14}, v_min, v_max, "speed along both lines (km/h)");
  std::vector<LegendItem> lines = {
      {"optimal line " + seconds(r.time_s), palette::kInk, LegendMark::kGradientCased, 4},
      {std::string(kIdealShort) + " " + seconds(r.no_elimination.time_s), palette::kMuted,
       LegendMark::kGradientDashed, 2.4},
      {"mesh node (" + std::to_string(r.mesh.columns) + " per row)",
       {0.38, 0.42, 0.50},
       LegendMark::kDot,
       1.6},
      {"start", kStartMark},
  };
  // The legend lists only what is drawn: no optimal line when none is feasible.
  if (!r.time_s) lines.erase(lines.begin());
  std::vector<LegendItem> gates = {
      {"pole, pass on its left", palette::kLeftPole, LegendMark::kDot, 5},
      {"pole, pass on its right", palette::kRightPole, LegendMark::kDot, 5},
      {"gate line (mesh row), pole's colour", palette::kLeftPole, LegendMark::kBox, 2},
      {"finish line", palette::kInk, LegendMark::kChequer, 3},
  };
  if (std::any_of(r.carving.gates.begin(), r.carving.gates.end(), skids)) {
    gates.push_back(
        {"skids (turn tighter than R " + format_fixed(r.carving.carving_radius_m, 0) + " m)",
         kSkidMark});
  }
  const double lx = area.x + 360;
  draw_legend(cr, lx, key_y, lines);
  const double gates_x = lx + legend_size(cr, lines).w + 16;
  draw_legend(cr, gates_x, key_y, gates);
  // Scale bar and the fall-line arrow right of the legends, never on them: the plate is a
  // true-scale top view.
  const Strip& last = strips.back();
  const double px_per_m = last.axes.frame.w / (last.axes.x_max - last.axes.x_min);
  const double side_x = std::max(gates_x + legend_size(cr, gates).w + 28, width_px - 330.0);
  draw_scale_bar(cr, side_x, key_y + 34, px_per_m, 200, "m");
  FurnitureScope arrow("downhill arrow");
  arrow.include({side_x, key_y + 64, side_x + 120, key_y + 76});
  const double ay = key_y + 70;
  set_color(cr, palette::kInk);
  cairo_set_line_width(cr, 2);
  cairo_move_to(cr, side_x, ay);
  cairo_line_to(cr, side_x + 112, ay);
  cairo_stroke(cr);
  cairo_move_to(cr, side_x + 120, ay);
  cairo_line_to(cr, side_x + 108, ay - 6);
  cairo_line_to(cr, side_x + 108, ay + 6);
  cairo_close_path(cr);
  cairo_fill(cr);
  draw_text(cr, side_x + 128, ay, "downhill (fall line)", {12, false, palette::kInk}, HAlign::kLeft,
            VAlign::kMiddle);
  draw_text(cr, side_x, ay + 24, "top view at true scale; +x is the skier's right",
            {11, false, palette::kMuted}, HAlign::kLeft, VAlign::kMiddle);
}

void plot_series(cairo_t* cr, const Axes& a, const std::vector<SkiNode>& line,
                 const MarkStyle& style, bool time) {
  if (line.empty()) return;
  SavedState saved(cr);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double px = a.px(line[i].y);
    if (time) {
      if (i == 0)
        cairo_move_to(cr, px, a.py(line[i].t_s));
      else
        cairo_line_to(cr, px, a.py(line[i].t_s));
      continue;
    }
    // Speed arrives at a node and drops there by the turn penalty: a vertical step.
    const double v_in = arrival_speed(line[i]) * kKmhPerMps;
    const double v_out = line[i].v_mps * kKmhPerMps;
    if (i == 0)
      cairo_move_to(cr, px, a.py(v_in));
    else
      cairo_line_to(cr, px, a.py(v_in));
    if (v_out != v_in) cairo_line_to(cr, px, a.py(v_out));
  }
  use_line_style(cr, style);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

/** Dashed verticals at the gates; with `labels`, gate numbers in the band above the frame
 *  (a number that has no room there is left out rather than drawn over its neighbour). */
void gate_markers(cairo_t* cr, const Axes& a, const SkiResult& r, bool labels) {
  if (labels) {
    LabelPlacer placer(cr, {a.frame.x - 16, a.frame.y - 21, a.frame.w + 32, 20});
    for (std::size_t gi = 0; gi < r.course.gates.size(); ++gi) {
      const auto& g = r.course.gates[gi];
      placer.add("G" + std::to_string(gi + 1), {10.5, true, pole_color(g.pass)},
                 std::round(a.px(g.y)) + 0.5, a.frame.y - 1, 1, LabelPlacer::kNorth, true);
    }
    placer.draw();
    return;
  }
  SavedState saved(cr);
  for (std::size_t gi = 0; gi < r.course.gates.size(); ++gi) {
    const auto& g = r.course.gates[gi];
    use_line_style(cr, {pole_color(g.pass), LegendMark::kDashed, 1}, 0.55);
    const double x = std::round(a.px(g.y)) + 0.5;
    cairo_move_to(cr, x, a.frame.y);
    cairo_line_to(cr, x, a.frame.y + a.frame.h);
    cairo_stroke(cr);
  }
}

/** Speed and elapsed time against distance down the fall line, both lines, gate splits. */
void draw_ski_speed(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Speed and elapsed time: " + r.course.name,
                    std::string("along the fall line: optimal line (with turn losses) vs the ") +
                        kIdealNote + "; speed steps down where a turn costs speed");
  double y_lo = std::min(r.course.start_y, r.course.finish_y);
  double y_hi = std::max(r.course.start_y, r.course.finish_y);
  double v_lo = 0, v_hi = 1, t_hi = 1;
  for (const auto* line : {&r.line, &r.no_elimination.line}) {
    for (const auto& n : *line) {
      v_hi = std::max({v_hi, n.v_mps, arrival_speed(n)});
      t_hi = std::max(t_hi, n.t_s);
    }
  }
  v_hi *= kKmhPerMps;
  nice_range(v_lo, v_hi, 5);
  double t_lo = 0;
  nice_range(t_lo, t_hi, 5);
  const double left = 90, right = width_px - 300.0;
  Axes speed;
  speed.frame = {left, 100, right - left, 330};
  speed.x_min = y_lo, speed.x_max = y_hi, speed.y_min = v_lo, speed.y_max = v_hi;
  Axes time = speed;
  time.frame = {left, 500, right - left, height_px - 500.0 - 70};
  time.y_min = t_lo, time.y_max = t_hi;
  AxesStyle ss;
  ss.x_label = "";
  ss.y_label = "speed (km/h)";
  draw_axes(cr, speed, ss);
  AxesStyle ts;
  ts.x_label = "y: distance down the fall line (m)";
  ts.y_label = "elapsed time (s)";
  draw_axes(cr, time, ts);
  for (const Axes* a : {&speed, &time}) {
    {
      ClipTo clip(cr, a->frame);
      gate_markers(cr, *a, r, false);
      const bool is_time = a == &time;
      plot_series(cr, *a, r.line, kOptimalSeries, is_time);
      plot_series(cr, *a, r.no_elimination.line, kIdealSeries, is_time);
    }
    gate_markers(cr, *a, r, true);
  }
  // Split markers on both panels.
  for (const auto& sp : r.splits) {
    if (sp.gate < 0 || sp.gate >= static_cast<int>(r.course.gates.size())) continue;
    const double gy = r.course.gates[static_cast<std::size_t>(sp.gate)].y;
    for (const Axes* a : {&speed, &time}) {
      const double val = a == &time ? sp.t_s : sp.v_mps * kKmhPerMps;
      cairo_arc(cr, a->px(gy), a->py(val), 3.6, 0, 2 * M_PI);
      set_color(cr, palette::kBest);
      cairo_fill_preserve(cr);
      set_color(cr, {1, 1, 1});
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
    }
  }
  std::vector<LegendItem> items = {
      {"optimal line " + seconds(r.time_s), kOptimalSeries},
      {std::string(kIdealShort) + " " + seconds(r.no_elimination.time_s), kIdealSeries},
      {"gate split", palette::kBest, LegendMark::kDot, 3.6},
  };
  // A row between the two panels, below the speed panel's tick labels: never over a curve.
  draw_legend_row(cr, speed.frame.x, speed.frame.y + speed.frame.h + 42, items);
  // Split table: what a coach reads first. Columns as wide as their widest cell, so no two
  // cells touch ("G29 right" beside "101.50").
  const TextStyle hs{11.5, true, palette::kMuted};
  const TextStyle cs{11.5, false, palette::kInk};
  const TextStyle bs{11.5, true, palette::kInk};
  std::vector<std::array<std::string, 4>> rows;
  std::vector<Rgb> gate_colors;
  for (const auto& sp : r.splits) {
    std::array<std::string, 4> row{"G" + std::to_string(sp.gate + 1), format_fixed(sp.t_s, 2),
                                   format_fixed(sp.v_mps * kKmhPerMps, 1), ""};
    Rgb c = palette::kInk;
    if (sp.gate >= 0 && sp.gate < static_cast<int>(r.course.gates.size())) {
      const auto& g = r.course.gates[static_cast<std::size_t>(sp.gate)];
      row[0] += " " + model::json_name(g.pass);
      c = pole_color(g.pass);
      if (const SkiNode* n = node_at_y(r.no_elimination.line, g.y)) {
        row[3] = (sp.t_s - n->t_s >= 0 ? "+" : "") + format_fixed(sp.t_s - n->t_s, 2);
      }
    }
    rows.push_back(row);
    gate_colors.push_back(c);
  }
  std::array<std::string, 4> finish{
      "finish", r.time_s ? format_fixed(*r.time_s, 2) : "n/a",
      r.line.empty() ? "" : format_fixed(r.line.back().v_mps * kKmhPerMps, 1),
      r.time_s && r.no_elimination.time_s
          ? "+" + format_fixed(*r.time_s - *r.no_elimination.time_s, 2)
          : ""};
  const std::array<std::string, 4> head{"gate", "t (s)", "v (km/h)", "Δ ideal (s)"};
  std::array<double, 4> col_w{};
  for (int c = 0; c < 4; ++c) {
    col_w[c] = std::max(text_width(cr, head[c], hs), text_width(cr, finish[c], bs));
    for (const auto& row : rows) col_w[c] = std::max(col_w[c], text_width(cr, row[c], cs));
  }
  constexpr double kColGap = 14;
  const double table_w = col_w[0] + col_w[1] + col_w[2] + col_w[3] + 3 * kColGap;
  const double tx = std::max(right + 24, width_px - 20.0 - table_w);
  // Right edges of the number columns.
  const double c1 = tx + col_w[0] + kColGap + col_w[1];
  const double c2 = c1 + kColGap + col_w[2];
  const double c3 = c2 + kColGap + col_w[3];
  double ty = 100;
  draw_text(cr, tx, ty, "Gate splits", {14, true, palette::kInk});
  ty += 22;
  draw_text(cr, tx, ty, head[0], hs);
  draw_text(cr, c1, ty, head[1], hs, HAlign::kRight);
  draw_text(cr, c2, ty, head[2], hs, HAlign::kRight);
  draw_text(cr, c3, ty, head[3], hs, HAlign::kRight);
  ty += 6;
  set_color(cr, palette::kGrid);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, tx, ty + 0.5);
  cairo_line_to(cr, c3 + 2, ty + 0.5);
  cairo_stroke(cr);
  const double row_h = std::min(19.0, (height_px - ty - 40) / static_cast<double>(rows.size() + 1));
  for (std::size_t i = 0; i <= rows.size(); ++i) {
    ty += row_h;
    const auto& row = i < rows.size() ? rows[i] : finish;
    const TextStyle& st = i < rows.size() ? cs : bs;
    draw_text(cr, tx, ty, row[0], i < rows.size() ? TextStyle{11.5, true, gate_colors[i]} : bs);
    draw_text(cr, c1, ty, row[1], st, HAlign::kRight);
    draw_text(cr, c2, ty, row[2], st, HAlign::kRight);
    draw_text(cr, c3, ty, row[3], st, HAlign::kRight);
  }
}

/** The answer's passes (coarse mesh, band passes, polish) and what they establish: converged
 *  only when the last band pass met the tolerance, never otherwise. */
void draw_refinement_table(cairo_t* cr, const SkiResult& r, double tx, double ty) {
  const model::SkiRefinement& rf = r.refinement;
  draw_text(cr, tx, ty, "The answer's passes", {14, true, palette::kInk});
  ty += 22;
  const TextStyle hs{12, true, palette::kMuted};
  const TextStyle cs{11.5, false, palette::kInk};
  const double cols[] = {tx + 20, tx + 110, tx + 220, tx + 330, tx + 450};
  draw_text(cr, cols[0], ty, "#", hs, HAlign::kRight);
  draw_text(cr, cols[1], ty, "step", hs, HAlign::kRight);
  draw_text(cr, cols[2], ty, "band (± m)", hs, HAlign::kRight);
  draw_text(cr, cols[3], ty, "time (s)", hs, HAlign::kRight);
  draw_text(cr, cols[4], ty, "ideal (s)", hs, HAlign::kRight);
  // Long runs of band passes show their first and last few, so the table fits the plate.
  const std::size_t n = rf.passes.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > 11 && i >= 4 && i + 5 < n) {
      if (i == 4) {
        ty += 17;
        draw_text(cr, cols[1], ty, "… " + std::to_string(n - 9) + " more", cs, HAlign::kRight);
      }
      continue;
    }
    const model::SkiPass& p = rf.passes[i];
    ty += 17;
    draw_text(cr, cols[0], ty, std::to_string(i), cs, HAlign::kRight);
    draw_text(cr, cols[1], ty, model::json_name(p.kind), cs, HAlign::kRight);
    draw_text(cr, cols[2], ty,
              p.kind == model::SkiPassKind::kBand ? format_fixed(p.band_half_width_m, 3) : "", cs,
              HAlign::kRight);
    draw_text(cr, cols[3], ty, p.time_s ? format_fixed(*p.time_s, 4) : "none", cs, HAlign::kRight);
    draw_text(cr, cols[4], ty,
              p.no_elimination_time_s ? format_fixed(*p.no_elimination_time_s, 4) : "none", cs,
              HAlign::kRight);
  }
  ty += 28;
  const TextStyle ns{11.5, true, palette::kInk};
  const TextStyle ms{11.5, false, palette::kMuted};
  if (!rf.enabled) {
    draw_text(cr, tx, ty, "Single mesh: no refinement ran, so convergence is not assessed.", ns);
    return;
  }
  const std::string tol = format_fixed(100 * rf.tolerance, 3) + "%";
  if (rf.converged && rf.check && rf.check->fine_time_s) {
    const model::SkiConvergenceCheck& ck = *rf.check;
    draw_text(cr, tx, ty,
              "Converged: a finer mesh (rows between " + std::to_string(ck.fine_rows_between) +
                  ", " + std::to_string(ck.fine_columns) + " columns) gives " +
                  format_fixed(*ck.fine_time_s, 4) + " s, within " +
                  format_fixed(100 * ck.tolerance, 2) + "%",
              ns);
  } else if (rf.converged) {
    draw_text(cr, tx, ty, "Converged: the last band pass changed the time by at most " + tol, ns);
  } else {
    draw_text(cr, tx, ty,
              "Not converged: " + (rf.not_converged.empty()
                                       ? "the pass limit came before a change below " + tol
                                       : rf.not_converged),
              ns);
  }
  if (rf.error_estimate_s) {
    draw_text(cr, tx, ty + 17,
              "Estimated further fall from more band passes: " +
                  format_fixed(*rf.error_estimate_s, 4) + " s (before the polish).",
              ms);
  }
  draw_text(cr, tx, ty + 34,
            "The polish re-times its line with the true model and keeps it only if faster.", ms);
}

/** Final time against mesh columns (r.convergence), like the paper's Table 1. */
void draw_ski_convergence(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Mesh convergence: " + r.course.name,
                    "single nested meshes against mesh columns m (the paper's Table 1) and the "
                    "answer's refinement passes; rows between key rows fixed at " +
                        std::to_string(r.mesh.rows_between));
  auto pts = r.convergence;
  std::sort(pts.begin(), pts.end(),
            [](const auto& a, const auto& b) { return a.columns < b.columns; });
  double t_lo = 1e300, t_hi = -1e300;
  for (const auto& p : pts) {
    for (const auto& t : {p.time_s, p.no_elimination_time_s}) {
      if (t) {
        t_lo = std::min(t_lo, *t);
        t_hi = std::max(t_hi, *t);
      }
    }
  }
  // The answer (refined and polished) and its no-elimination bound, as reference levels.
  const std::optional<double> answer = r.time_s, bound = r.no_elimination.time_s;
  const bool refined = r.refinement.passes.size() > 1;
  for (const auto& t : {answer, bound}) {
    if (t && refined) {
      t_lo = std::min(t_lo, *t);
      t_hi = std::max(t_hi, *t);
    }
  }
  if (t_lo > t_hi) t_lo = 0, t_hi = 1;
  const double span = std::max(t_hi - t_lo, 0.01 * std::abs(t_hi));
  t_lo -= 0.08 * span;
  t_hi += 0.12 * span;
  nice_range(t_lo, t_hi, 6);
  Axes a;
  a.frame = {100, 100, 720, height_px - 100.0 - 80};
  const double c_lo = pts.empty() ? 1 : std::log2(std::max(1, pts.front().columns));
  const double c_hi = pts.empty() ? 2 : std::log2(std::max(1, pts.back().columns));
  a.x_min = c_lo - 0.35;
  a.x_max = std::max(c_hi, c_lo + 1) + 0.35;
  a.y_min = t_lo;
  a.y_max = t_hi;
  AxesStyle st;
  st.x_label = "mesh columns m (log scale)";
  st.y_label = "final time (s)";
  for (const auto& p : pts) st.x_tick_values.push_back(std::log2(std::max(1, p.columns)));
  st.x_format = [](double v) { return format_fixed(std::exp2(v), 0); };
  draw_axes(cr, a, st);
  const MarkStyle series_style[2] = {{palette::kBest, LegendMark::kLine, 2.6},
                                     {palette::kReference, LegendMark::kDashed, 2}};
  const std::vector<LegendItem> legend = {{"single mesh, with turn losses", series_style[0]},
                                          {kIdealNote, series_style[1]}};
  // The legend in the upper right, where times are lowest (fine meshes): reserved first.
  const Frame lsize = legend_size(cr, legend);
  LabelPlacer labels(cr, a.frame);
  labels.reserve({a.frame.x + a.frame.w - 10 - lsize.w, a.frame.y + 10, a.frame.x + a.frame.w - 10,
                  a.frame.y + 10 + lsize.h});
  if (refined) {
    // The answer (refined and polished) and its ideal line, as reference levels.
    for (int level = 0; level < 2; ++level) {
      const auto& t = level == 0 ? answer : bound;
      if (!t) continue;
      {
        ClipTo clip(cr, a.frame);
        SavedState saved(cr);
        const double dash[] = {2, 3};
        cairo_set_dash(cr, dash, 2, 0);
        set_color(cr, level == 0 ? palette::kBest : palette::kReference);
        cairo_set_line_width(cr, 1.4);
        cairo_move_to(cr, a.frame.x, a.py(*t));
        cairo_line_to(cr, a.frame.x + a.frame.w, a.py(*t));
        cairo_stroke(cr);
      }
      labels.avoid_segment(a.frame.x, a.py(*t), a.frame.x + a.frame.w, a.py(*t), 1.5);
      labels.add((level == 0 ? "answer, refined and polished: " : "ideal line, refined: ") +
                     format_fixed(*t, 3) + " s",
                 {11.5, level == 0, level == 0 ? palette::kBest : palette::kReference},
                 a.frame.x + 0.7 * a.frame.w, a.py(*t), 10,
                 level == 0 ? LabelPlacer::kNorth : LabelPlacer::kSouth);
    }
  }
  for (int series = 0; series < 2; ++series) {
    std::vector<double> xs, ys;
    for (const auto& p : pts) {
      const auto& t = series == 0 ? p.time_s : p.no_elimination_time_s;
      if (!t) continue;
      xs.push_back(a.px(std::log2(std::max(1, p.columns))));
      ys.push_back(a.py(*t));
    }
    {
      ClipTo clip(cr, a.frame);
      SavedState saved(cr);
      bool open = false;
      for (const auto& p : pts) {
        const auto& t = series == 0 ? p.time_s : p.no_elimination_time_s;
        if (!t) {
          open = false;
          continue;
        }
        const double x = a.px(std::log2(std::max(1, p.columns))), y = a.py(*t);
        if (!open)
          cairo_move_to(cr, x, y);
        else
          cairo_line_to(cr, x, y);
        open = true;
      }
      use_line_style(cr, series_style[series]);
      cairo_stroke(cr);
    }
    labels.avoid_line(xs, ys, 2);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      draw_marker(cr, xs[i], ys[i], {series_style[series].color, LegendMark::kDot, 4.5});
      labels.reserve_marker(xs[i], ys[i], 5);
    }
  }
  for (int series = 0; series < 2; ++series) {
    for (const auto& p : pts) {
      const auto& t = series == 0 ? p.time_s : p.no_elimination_time_s;
      if (!t) continue;
      labels.add(format_fixed(*t, 2) + " s", {11.5, series == 0, series_style[series].color},
                 a.px(std::log2(std::max(1, p.columns))), a.py(*t), 8,
                 series == 0 ? LabelPlacer::kNorthEast : LabelPlacer::kSouthEast);
    }
  }
  labels.draw();
  if (pts.empty()) {
    draw_label(cr, a.frame.x + 20, a.frame.y + 20, "No convergence sequence in this result",
               {15, true, palette::kMuted}, HAlign::kLeft, VAlign::kTop);
  }
  draw_legend(cr, a.frame.x + a.frame.w - 10, a.frame.y + 10, legend, true);
  // The table beside it, with the relative change towards the finest mesh.
  const double tx = 860;
  double ty = 110;
  draw_text(cr, tx, ty, "Table: single nested meshes", {14, true, palette::kInk});
  ty += 26;
  const TextStyle hs{12, true, palette::kMuted};
  // No measured durations on a plate: the same course must give the same pixels; the report's
  // tables carry the recorded compute times.
  const double cols[] = {tx + 36, tx + 130, tx + 250, tx + 350, tx + 470};
  draw_text(cr, cols[0], ty, "m", hs, HAlign::kRight);
  draw_text(cr, cols[1], ty, "time (s)", hs, HAlign::kRight);
  draw_text(cr, cols[2], ty, "ideal (s)", hs, HAlign::kRight);
  draw_text(cr, cols[3], ty, refined ? "vs answer" : "vs finest", hs, HAlign::kRight);
  draw_text(cr, cols[4], ty, "sims (M)", hs, HAlign::kRight);
  ty += 7;
  set_color(cr, palette::kGrid);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, tx, ty + 0.5);
  cairo_line_to(cr, cols[4] + 2, ty + 0.5);
  cairo_stroke(cr);
  // The reference is the answer when refinement ran, else the finest mesh's time (0: none).
  double finest = refined && answer ? *answer : 0.0;
  for (auto it = pts.rbegin(); finest == 0 && it != pts.rend(); ++it)
    finest = it->time_s.value_or(0);
  const TextStyle cs{12, false, palette::kInk};
  for (const auto& p : pts) {
    ty += 22;
    draw_text(cr, cols[0], ty, std::to_string(p.columns), cs, HAlign::kRight);
    draw_text(cr, cols[1], ty, p.time_s ? format_fixed(*p.time_s, 3) : "none", cs, HAlign::kRight);
    draw_text(cr, cols[2], ty,
              p.no_elimination_time_s ? format_fixed(*p.no_elimination_time_s, 3) : "none", cs,
              HAlign::kRight);
    std::string rel = "";
    if (p.time_s && finest > 0) {
      const double pct = 100 * (*p.time_s - finest) / finest;
      rel = (pct >= 0 ? "+" : "") + format_fixed(pct, 2) + "%";
    }
    draw_text(cr, cols[3], ty, rel, cs, HAlign::kRight);
    draw_text(cr, cols[4], ty, format_fixed(static_cast<double>(p.simulations) / 1e6, 2), cs,
              HAlign::kRight);
  }
  ty += 36;
  draw_refinement_table(cr, r, tx, ty);
}

}  // namespace

Rgb pole_color(model::SkiGatePass pass) {
  switch (pass) {
    case model::SkiGatePass::kLeft:
      return palette::kLeftPole;
    case model::SkiGatePass::kRight:
      return palette::kRightPole;
    case model::SkiGatePass::kThrough:
      break;
  }
  return palette::kInk;
}

const SkiNode* node_at_y(const std::vector<SkiNode>& line, double y) {
  const SkiNode* best = nullptr;
  for (const auto& n : line) {
    if (!best || std::abs(n.y - y) < std::abs(best->y - y)) best = &n;
  }
  return best;
}

double arrival_speed(const model::SkiNode& n) { return n.v_in_mps > 0 ? n.v_in_mps : n.v_mps; }

SpeedScale speed_scale(const SkiResult& r) {
  SpeedScale s{0, 0};
  for (const auto* line : {&r.line, &r.no_elimination.line}) {
    for (const auto& n : *line) s.hi_kmh = std::max({s.hi_kmh, n.v_mps, arrival_speed(n)});
  }
  s.hi_kmh *= kKmhPerMps;
  if (!(s.hi_kmh > 0)) s.hi_kmh = 10;  // no line at all: a plain 0-10 km/h scale, never -1..1
  nice_range(s.lo_kmh, s.hi_kmh, 5);
  return s;
}

std::vector<Plate> ski_plates(const SkiResult& r, const std::string& prefix) {
  auto shared = std::make_shared<const SkiResult>(r);
  std::vector<Plate> plates;
  plates.push_back(
      {prefix + "course", "Course and mesh",
       "Top view at true scale: corridor, poles and gate lines, every mesh node, the "
       "optimal line and the ideal line ignoring turn losses (a lower bound, not skiable), both "
       "coloured by speed.",
       kSkiCourseW, kSkiCourseH,
       [shared](cairo_t* cr) { draw_ski_course(cr, *shared, kSkiCourseW, kSkiCourseH); }});
  plates.push_back(
      {prefix + "speed", "Speed and elapsed time",
       "Speed and elapsed time along the fall line for both lines, with gate splits.", kSkiSpeedW,
       kSkiSpeedH, [shared](cairo_t* cr) { draw_ski_speed(cr, *shared, kSkiSpeedW, kSkiSpeedH); }});
  if (!r.convergence.empty()) {
    plates.push_back({prefix + "convergence", "Mesh convergence",
                      "Final time against the number of mesh columns.", kSkiConvergenceW,
                      kSkiConvergenceH, [shared](cairo_t* cr) {
                        draw_ski_convergence(cr, *shared, kSkiConvergenceW, kSkiConvergenceH);
                      }});
  }
  for (auto& p : run_plates(shared, prefix)) plates.push_back(std::move(p));
  plates.push_back(slope_3d_plate(shared, prefix + "slope-3d"));
  return plates;
}

}  // namespace optiline::render
