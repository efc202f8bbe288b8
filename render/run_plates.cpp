// The coaching plates (src/coach/README.md §Athlete runs), in a coach's words: "behind the optimal
// line", "time lost to the line" (the model's time of the athlete's line minus the optimal line's),
// "time lost to the skiing" (the measured time minus the model's time of the same line), km/h.
#include "render/run_plates.hpp"

#include <algorithm>
#include <cmath>

#include "render/cairo/label_placer.hpp"
#include "render/run_plate_parts.hpp"
#include "render/ski_plates.hpp"
#include "render/terrain_map.hpp"

namespace optiline::render {
namespace run_parts {

using model::SkiResult;
using model::SkiRun;

MarkStyle run_style(std::size_t i) { return {run_color(i), LegendMark::kLine, 2.4}; }

std::string secs(double t) { return format_fixed(t, 2) + " s"; }

std::string signed_secs(double t) {
  return (t >= 0 ? "+" : "−") + format_fixed(std::abs(t), 2) + " s";
}

std::string signed_secs_sigma(double t, const std::optional<double>& sigma) {
  std::string s = (t >= 0 ? "+" : "−") + format_fixed(std::abs(t), 2);
  if (sigma) s += " ± " + format_fixed(*sigma, 2);
  s += " s";
  if (model::within_noise(t, sigma)) s += ", within noise";
  return s;
}

std::vector<std::size_t> rank_order(const SkiResult& r) {
  std::vector<std::size_t> order(r.runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return r.runs[a].rank < r.runs[b].rank; });
  return order;
}

std::vector<LegendItem> run_legend(const SkiResult& r, bool with_optimal) {
  std::vector<LegendItem> items;
  if (with_optimal && r.time_s) {
    items.push_back({"optimal line " + secs(*r.time_s), kOptimalStyle});
  }
  for (std::size_t i : rank_order(r)) {
    const SkiRun& run = r.runs[i];
    std::string label =
        std::to_string(run.rank) + ". " + model::run_label(run) + "  " + secs(run.time_s);
    for (int g : run.missed_gates) label += " (missed G" + std::to_string(g) + ")";
    items.push_back({label, run_style(i)});
  }
  return items;
}

void delta_background(cairo_t* cr, const Axes& a, const SkiResult& r) {
  gate_verticals(cr, a, r);
  set_color(cr, palette::kInk);
  cairo_set_line_width(cr, 1.6);
  cairo_move_to(cr, a.frame.x, std::round(a.py(0)) + 0.5);
  cairo_line_to(cr, a.frame.x + a.frame.w, std::round(a.py(0)) + 0.5);
  cairo_stroke(cr);
}

void gate_verticals(cairo_t* cr, const Axes& a, const SkiResult& r) {
  SavedState saved(cr);
  const double dash[] = {3, 4};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1);
  for (std::size_t gi = 0; gi < r.course.gates.size(); ++gi) {
    const auto& g = r.course.gates[gi];
    const double x = std::round(a.px(g.y)) + 0.5;
    set_color(cr, pole_color(g.pass), 0.5);
    cairo_move_to(cr, x, a.frame.y);
    cairo_line_to(cr, x, a.frame.y + a.frame.h);
    cairo_stroke(cr);
  }
}

void gate_numbers(cairo_t* cr, const Axes& a, const SkiResult& r) {
  for (std::size_t gi = 0; gi < r.course.gates.size(); ++gi) {
    const auto& g = r.course.gates[gi];
    draw_text(cr, a.px(g.y), a.frame.y - 6, "G" + std::to_string(gi + 1),
              {10.5, true, pole_color(g.pass)}, HAlign::kCenter, VAlign::kBaseline);
  }
}

void stroke_xy(cairo_t* cr, const std::vector<double>& xs, const std::vector<double>& ys,
               const MarkStyle& style, double alpha) {
  if (xs.size() < 2) return;
  SavedState saved(cr);
  path_polyline(cr, xs, ys);
  use_line_style(cr, style, alpha);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
}

double right_margin(cairo_t* cr, const std::vector<LegendItem>& legend) {
  return std::max(330.0, legend_size(cr, legend).w + 12 + 24);
}

double y_lo(const SkiResult& r) { return std::min(r.course.start_y, r.course.finish_y); }
double y_hi(const SkiResult& r) { return std::max(r.course.start_y, r.course.finish_y); }

Axes fall_line_axes(cairo_t* cr, const SkiResult& r, int width_px, int height_px, double right,
                    double lo, double hi, const std::string& y_label) {
  Axes a;
  a.frame = {90, 100, width_px - 90.0 - right, height_px - 100.0 - 70};
  a.x_min = y_lo(r);
  a.x_max = y_hi(r);
  a.y_min = lo;
  a.y_max = hi;
  AxesStyle st;
  st.x_label = "y: distance down the fall line (m)";
  st.y_label = y_label;
  draw_axes(cr, a, st);
  return a;
}

void error_bar(cairo_t* cr, const Axes& a, double x_px, double value, double sigma, Rgb color) {
  const double lo = a.py(value - model::kNoiseSigmas * sigma);
  const double hi = a.py(value + model::kNoiseSigmas * sigma);
  SavedState saved(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  set_color(cr, color);
  cairo_set_line_width(cr, 1.4);
  cairo_move_to(cr, x_px, lo);
  cairo_line_to(cr, x_px, hi);
  for (double y : {lo, hi}) {
    cairo_move_to(cr, x_px - 4, y);
    cairo_line_to(cr, x_px + 4, y);
  }
  cairo_stroke(cr);
}

}  // namespace run_parts

namespace {

using model::SkiResult;
using model::SkiRun;
using namespace run_parts;

}  // namespace

Rgb run_color(std::size_t i) {
  // Okabe-Ito colours (distinct for colour-blind readers), then darker variants; red is the
  // optimal answer elsewhere and ink is the optimal line here, so neither is used.
  static constexpr Rgb kColors[] = {{0.00, 0.45, 0.70}, {0.90, 0.62, 0.00}, {0.00, 0.62, 0.45},
                                    {0.80, 0.47, 0.65}, {0.34, 0.71, 0.91}, {0.84, 0.37, 0.00},
                                    {0.55, 0.42, 0.20}, {0.45, 0.30, 0.65}, {0.40, 0.55, 0.10},
                                    {0.95, 0.35, 0.55}};
  return kColors[i % (sizeof kColors / sizeof kColors[0])];
}

namespace {

/** A cross where each run crossed the row of a gate it missed, kept clear by the label placer. */
void draw_missed_gates(cairo_t* cr, const SkiResult& r, const Axes& a, LabelPlacer& labels) {
  const auto& c = r.course;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    for (const auto& g : r.runs[i].gates) {
      if (g.passed || g.gate < 1 || g.gate > static_cast<int>(c.gates.size())) continue;
      const double px = a.px(c.gates[static_cast<std::size_t>(g.gate - 1)].y), py = a.py(g.x_m);
      for (const auto& [w, col] : {std::pair{4.5, Rgb{1, 1, 1}}, std::pair{2.4, run_color(i)}}) {
        set_color(cr, col);
        cairo_set_line_width(cr, w);
        cairo_move_to(cr, px - 6, py - 6);
        cairo_line_to(cr, px + 6, py + 6);
        cairo_move_to(cr, px - 6, py + 6);
        cairo_line_to(cr, px + 6, py - 6);
        cairo_stroke(cr);
      }
      labels.reserve_marker(px, py, 8);
    }
  }
}

/** The runs' legend under the plot (two columns when there are many runs) and the gates' at the
 *  right. */
void draw_runs_course_legend(cairo_t* cr, const SkiResult& r, const Axes& a, double left_x,
                             int width_px) {
  const double key_y = a.frame.y + a.frame.h + 56;
  const auto items = run_legend(r, true);
  // Two columns of the legend when there are many runs.
  const std::size_t half = items.size() > 6 ? (items.size() + 1) / 2 : items.size();
  const std::vector<LegendItem> left(items.begin(), items.begin() + static_cast<long>(half));
  const std::vector<LegendItem> right(items.begin() + static_cast<long>(half), items.end());
  draw_legend(cr, left_x, key_y, left);
  if (!right.empty()) draw_legend(cr, left_x + legend_size(cr, left).w + 16, key_y, right);
  std::vector<LegendItem> gates = {
      {"pole, pass on its left", palette::kLeftPole, LegendMark::kDot, 5},
      {"pole, pass on its right", palette::kRightPole, LegendMark::kDot, 5},
      {"gate line", palette::kMuted, LegendMark::kBox, 2},
  };
  if (r.terrain) {
    const HeightRange range = height_range(*r.terrain);
    gates.push_back({contour_legend_text(contour_interval(range.hi_m - range.lo_m)), kContourInk,
                     LegendMark::kLine, 1.3});
  }
  draw_legend(cr, width_px - 30.0, key_y, gates, true);
}

}  // namespace

void draw_runs_course(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  const auto& c = r.course;
  draw_plate_header(cr, width_px, height_px, "Runs on the course: " + c.name,
                    "top view at true scale; each athlete's line in its colour, the optimal line "
                    "in black; a cross marks a gate passed on the wrong side");
  const double lo = y_lo(r) - 2, hi = y_hi(r) + 2;
  const double x_lo = c.corridor_x_min - 1, x_hi = c.corridor_x_max + 1;
  const Frame area{80, 96, width_px - 80.0 - 30, height_px - 96.0 - 190};
  const double scale = std::min(area.w / (hi - lo), area.h / (x_hi - x_lo));
  Axes a;
  a.frame = {area.x, area.y, (hi - lo) * scale, (x_hi - x_lo) * scale};
  a.x_min = lo;
  a.x_max = hi;
  a.y_min = x_lo;
  a.y_max = x_hi;
  a.y_down = true;
  AxesStyle st;
  st.x_label = "y: distance down the fall line (m)";
  st.y_label = "x (m)";
  st.x_ticks = std::max(4, static_cast<int>(a.frame.w / 90));
  st.y_ticks = std::max(2, static_cast<int>(a.frame.h / 45));
  draw_axes(cr, a, st);
  LabelPlacer labels(cr, a.frame);
  TerrainLayer terrain;
  {
    ClipTo clip(cr, a.frame);
    if (r.terrain) {  // the relief and contours under the lines, as on the course plate
      std::vector<CanvasLine> lines(1), marks;
      for (const auto& n : r.line)
        lines[0].xs.push_back(a.px(n.y)), lines[0].ys.push_back(a.py(n.x));
      for (const auto& run : r.runs) {
        CanvasLine l;
        for (const auto& p : run.track) l.xs.push_back(a.px(p.y)), l.ys.push_back(a.py(p.x));
        lines.push_back(std::move(l));
      }
      for (const auto& g : c.gates) {
        const double px = a.px(g.y), py = a.py(g.x);
        marks.push_back({{px - 24, px + 24}, {py - 16, py + 16}});
        marks.push_back({{px - 24, px + 24}, {py + 16, py - 16}});
        marks.push_back({{px, px}, {a.py(g.line_x_min), a.py(g.line_x_max)}});
      }
      terrain = draw_terrain_top_view(cr, a, *r.terrain, lines, marks);
      for (const Box& b : terrain.boxes()) labels.reserve(b);
    } else {
      cairo_rectangle(cr, a.frame.x, a.py(c.corridor_x_min), a.frame.w,
                      a.py(c.corridor_x_max) - a.py(c.corridor_x_min));
      set_color(cr, {0.91, 0.95, 1.0});
      cairo_fill(cr);
    }
    for (const auto& g : c.gates) {
      set_color(cr, pole_color(g.pass), 0.25);
      cairo_set_line_width(cr, 7);
      cairo_move_to(cr, a.px(g.y), a.py(g.line_x_min));
      cairo_line_to(cr, a.px(g.y), a.py(g.line_x_max));
      cairo_stroke(cr);
    }
    set_color(cr, palette::kInk);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, a.px(c.finish_y),
                  a.py(c.finish_x_min) - (c.finish_x_min == c.finish_x_max ? 5 : 0));
    cairo_line_to(cr, a.px(c.finish_y),
                  a.py(c.finish_x_max) + (c.finish_x_min == c.finish_x_max ? 5 : 0));
    cairo_stroke(cr);
    draw_contour_labels(cr, terrain);
    {
      std::vector<double> xs, ys;
      for (const auto& n : r.line) {
        xs.push_back(a.px(n.y));
        ys.push_back(a.py(n.x));
      }
      stroke_xy(cr, xs, ys, {{1, 1, 1}, LegendMark::kLine, kOptimalStyle.width + 2.4});
      stroke_xy(cr, xs, ys, kOptimalStyle);
      labels.avoid_line(xs, ys, kOptimalStyle.width / 2 + 1);
    }
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
      std::vector<double> xs, ys;
      for (const auto& p : r.runs[i].track) {
        xs.push_back(a.px(p.y));
        ys.push_back(a.py(p.x));
      }
      stroke_xy(cr, xs, ys, run_style(i), 0.95);
      labels.avoid_line(xs, ys, run_style(i).width / 2 + 1);
    }
  }
  // Poles on top; gate numbers on the side away from the lines, placed by the label placer off
  // the poles, the optimal line and the runs.
  for (const auto& g : c.gates) {
    draw_marker(cr, a.px(g.y), a.py(g.x), {pole_color(g.pass), LegendMark::kDot, 5.5});
    labels.reserve_marker(a.px(g.y), a.py(g.x), 6);
  }
  for (std::size_t gi = 0; gi < c.gates.size(); ++gi) {
    const auto& g = c.gates[gi];
    // "right" pass: the lines are at larger x, drawn lower on the canvas, so label above.
    labels.add("G" + std::to_string(gi + 1), {11.5, true, pole_color(g.pass)}, a.px(g.y), a.py(g.x),
               9, g.pass == model::SkiGatePass::kLeft ? LabelPlacer::kSouth : LabelPlacer::kNorth);
  }
  draw_missed_gates(cr, r, a, labels);
  labels.draw();
  draw_runs_course_legend(cr, r, a, area.x, width_px);
}

namespace {

/** The table right of the delta chart: where each run finished against the optimal line, with
 *  its standard error, and the ideal run beside the optimal time. */
void finish_table(cairo_t* cr, const SkiResult& r, int width_px) {
  const double tx = width_px - 350.0;
  double ty = 110;
  draw_text(cr, tx, ty, "At the finish", {14, true, palette::kInk});
  ty += 8;
  for (std::size_t i : rank_order(r)) {
    const SkiRun& run = r.runs[i];
    ty += 22;
    set_color(cr, run_color(i));
    cairo_rectangle(cr, tx, ty - 9, 14, 10);
    cairo_fill(cr);
    draw_text(cr, tx + 22, ty,
              fit_text(cr, std::to_string(run.rank) + ". " + model::run_label(run),
                       {12, false, palette::kInk}, 150),
              {12, false, palette::kInk});
    // The loss with its standard error: a run within noise of the optimal line reads so.
    draw_text(cr, tx + 340, ty,
              signed_secs_sigma(run.time_s - run.optimal_time_s, run.time_sigma_s),
              {12, true, palette::kInk}, HAlign::kRight);
  }
  if (r.ideal_run) {
    ty += 30;
    draw_text(cr, tx, ty, "Ideal run (best sectors)", {12, true, palette::kInk});
    std::string ideal = secs(r.ideal_run->time_s);
    if (r.ideal_run->time_sigma_s)
      ideal = format_fixed(r.ideal_run->time_s, 2) + " ± " + secs(*r.ideal_run->time_sigma_s);
    draw_text(cr, tx + 340, ty, ideal, {12, true, palette::kInk}, HAlign::kRight);
    if (r.time_s) {  // the bound it is read against
      ty += 20;
      draw_text(cr, tx, ty, "Optimal line", {12, false, palette::kInk});
      draw_text(cr, tx + 340, ty, secs(*r.time_s), {12, false, palette::kInk}, HAlign::kRight);
    }
  }
}

}  // namespace

void draw_runs_delta(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Time gained and lost: " + r.course.name,
                    "each run's time minus the optimal line's at the same distance down the "
                    "course; rising: losing time, falling: gaining it back");
  double d_lo = 0, d_hi = 0;
  for (const auto& run : r.runs) {
    for (const auto& row : run.rows) {
      d_lo = std::min(d_lo, row.t_s - row.optimal_t_s);
      d_hi = std::max(d_hi, row.t_s - row.optimal_t_s);
    }
  }
  if (d_hi - d_lo < 0.2) d_hi = d_lo + 0.2;
  nice_range(d_lo, d_hi, 6);
  const Axes a =
      fall_line_axes(cr, r, width_px, height_px, 370, d_lo, d_hi, "behind the optimal line (s)");
  LabelPlacer labels(cr, a.frame);
  {
    ClipTo clip(cr, a.frame);
    delta_background(cr, a, r);
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
      std::vector<double> xs, ys;
      for (const auto& row : r.runs[i].rows) {
        xs.push_back(a.px(row.y));
        ys.push_back(a.py(row.t_s - row.optimal_t_s));
      }
      stroke_xy(cr, xs, ys, run_style(i));
      labels.avoid_line(xs, ys, 3);
    }
  }
  gate_numbers(cr, a, r);
  // "optimal line" on the zero line, where no run's trace is.
  labels.add("optimal line", {11, true, palette::kInk}, a.frame.x + a.frame.w - 50, a.py(0), 6,
             LabelPlacer::kNorth);
  labels.draw();
  finish_table(cr, r, width_px);
}

void draw_runs_speed(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Speed: " + r.course.name,
                    "each run's speed and the optimal line's (black) against the distance down "
                    "the course; dashed verticals are gates");
  double v_hi = 10;
  for (const auto& n : r.line) v_hi = std::max(v_hi, std::max(n.v_mps, n.v_in_mps) * 3.6);
  for (const auto& run : r.runs)
    for (const auto& p : run.track) v_hi = std::max(v_hi, p.v_mps * 3.6);
  double v_lo = 0;
  nice_range(v_lo, v_hi, 6);
  const auto legend = run_legend(r, true);
  const Axes a = fall_line_axes(cr, r, width_px, height_px, right_margin(cr, legend), v_lo, v_hi,
                                "speed (km/h)");
  {
    ClipTo clip(cr, a.frame);
    gate_verticals(cr, a, r);
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
      std::vector<double> xs, ys;
      for (const auto& p : r.runs[i].track) {
        xs.push_back(a.px(p.y));
        ys.push_back(a.py(p.v_mps * 3.6));
      }
      stroke_xy(cr, xs, ys, run_style(i));
    }
    {
      std::vector<double> xs, ys;
      for (const auto& n : r.line) {
        const double v_in = n.v_in_mps > 0 ? n.v_in_mps : n.v_mps;
        xs.push_back(a.px(n.y));
        ys.push_back(a.py(v_in * 3.6));
        if (n.v_mps != v_in) {  // the turn penalty's loss at the node: a step down
          xs.push_back(a.px(n.y));
          ys.push_back(a.py(n.v_mps * 3.6));
        }
      }
      stroke_xy(cr, xs, ys, kOptimalStyle);
    }
  }
  gate_numbers(cr, a, r);
  draw_legend(cr, width_px - 12.0, 100, legend, true);
}

namespace {

/** One bar of the loss plate: solid (the line) or light (the skiing), pale with a dashed
 *  outline where the loss is within noise, with its +-2 sigma whisker. */
void loss_bar(cairo_t* cr, const Axes& a, double x, double w, const std::optional<double>& v,
              const std::optional<double>& sigma, Rgb col, bool light) {
  if (!v) return;
  const double zero = a.py(0), y = a.py(*v);
  const bool noise = model::within_noise(*v, sigma);
  SavedState saved(cr);
  cairo_rectangle(cr, x, std::min(y, zero), w, std::abs(y - zero));
  set_color(cr, col, (light ? 0.35 : 1.0) * (noise ? 0.4 : 1.0));
  cairo_fill_preserve(cr);
  if (light || noise) {
    const double dash[] = {3, 2};
    if (noise) cairo_set_dash(cr, dash, 2, 0);
    set_color(cr, col);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
  if (sigma) error_bar(cr, a, x + w / 2, *v, *sigma, palette::kInk);
}

}  // namespace

void draw_runs_loss(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Where the time went: " + r.course.name,
                    "per sector and run, time lost to the line (solid: the athlete's line skied "
                    "as the model skis it, against the optimal line) and to the skiing (light)");
  std::size_t sectors = 0;
  for (const auto& run : r.runs) sectors = std::max(sectors, run.sectors.size());
  double lo = 0, hi = 0.1;
  for (const auto& run : r.runs) {
    for (const auto& s : run.sectors) {
      // The bars set the range; a whisker longer than it is clipped at the frame.
      for (const auto& v : {s.line_s, s.execution_s}) {
        if (!v) continue;
        lo = std::min(lo, *v);
        hi = std::max(hi, *v);
      }
    }
  }
  nice_range(lo, hi, 6);
  const auto legend = run_legend(r, false);
  Axes a;
  a.frame = {90, 100, width_px - 90.0 - right_margin(cr, legend), height_px - 100.0 - 90};
  a.x_min = 0;
  a.x_max = static_cast<double>(std::max<std::size_t>(sectors, 1));
  a.y_min = lo;
  a.y_max = hi;
  AxesStyle st;
  st.x_label = "sector";
  st.y_label = "time lost (s)";
  st.x_ticks = 0;
  st.x_tick_values = {};
  for (std::size_t s = 0; s < sectors; ++s)
    st.x_tick_values.push_back(static_cast<double>(s) + 0.5);
  const SkiRun* first = r.runs.empty() ? nullptr : &r.runs.front();
  st.x_format = [first](double v) {
    const auto s = static_cast<std::size_t>(v);
    if (!first || s >= first->sectors.size()) return std::string();
    return first->sectors[s].from + "–" + first->sectors[s].to;
  };
  draw_axes(cr, a, st);
  {
    ClipTo clip(cr, a.frame);
    const double zero = a.py(0);
    const double group_w = a.frame.w / std::max<double>(1, static_cast<double>(sectors));
    const double n = static_cast<double>(std::max<std::size_t>(1, r.runs.size()));
    const double pair_w = std::min(40.0, 0.8 * group_w / n);
    // Bars in each sector in rank order, as the legend lists the runs.
    const std::vector<std::size_t> order = rank_order(r);
    for (std::size_t place = 0; place < order.size(); ++place) {
      const std::size_t i = order[place];
      for (std::size_t s = 0; s < r.runs[i].sectors.size(); ++s) {
        const auto& sec = r.runs[i].sectors[s];
        const double gx = a.frame.x + group_w * static_cast<double>(s) + 0.1 * group_w +
                          pair_w * static_cast<double>(place);
        loss_bar(cr, a, gx, pair_w * 0.45, sec.line_s, sec.line_sigma_s, run_color(i), false);
        loss_bar(cr, a, gx + pair_w * 0.45, pair_w * 0.45, sec.execution_s, sec.execution_sigma_s,
                 run_color(i), true);
      }
    }
    set_color(cr, palette::kInk);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, a.frame.x, std::round(zero) + 0.5);
    cairo_line_to(cr, a.frame.x + a.frame.w, std::round(zero) + 0.5);
    cairo_stroke(cr);
  }
  std::vector<LegendItem> key = {
      {"time lost to the line", palette::kMuted, LegendMark::kBox, 2},
      {"time lost to the skiing", palette::kMuted, LegendMark::kHollowBox, 2},
      {"within noise: pale, dashed", palette::kMuted, LegendMark::kDashed, 2},
      {"whiskers: ± 2 standard errors", palette::kInk, LegendMark::kLine, 1.4},
  };
  const double ky = 100 + draw_legend(cr, width_px - 12.0, 100, key, true) + 12;
  draw_legend(cr, width_px - 12.0, ky, legend, true);
  draw_text(cr, a.frame.x, height_px - 22.0,
            "Below zero: faster than the optimal line there (on the line: a shorter or straighter "
            "path; in the skiing: carrying more speed than the model).",
            {11.5, false, palette::kMuted});
}

std::vector<Plate> run_plates(std::shared_ptr<const SkiResult> r, const std::string& prefix) {
  std::vector<Plate> plates;
  if (r->runs.empty()) return plates;
  plates.push_back({prefix + "runs-course", "Runs on the course",
                    "Each athlete's line and the optimal line, top view at true scale.",
                    kRunsCourseW, kRunsCourseH,
                    [r](cairo_t* cr) { draw_runs_course(cr, *r, kRunsCourseW, kRunsCourseH); }});
  plates.push_back({prefix + "runs-delta", "Time gained and lost",
                    "Each run's time behind the optimal line along the course (a delta trace).",
                    kRunsChartW, kRunsChartH,
                    [r](cairo_t* cr) { draw_runs_delta(cr, *r, kRunsChartW, kRunsChartH); }});
  plates.push_back({prefix + "runs-speed", "Speed",
                    "Speed of each run and of the optimal line along the course, km/h.",
                    kRunsChartW, kRunsChartH,
                    [r](cairo_t* cr) { draw_runs_speed(cr, *r, kRunsChartW, kRunsChartH); }});
  if (r->terrain) {
    plates.push_back({prefix + "runs-profile", "Slope profile",
                      "The ground's height and grade under the optimal line and each run, from "
                      "the course's terrain.",
                      kRunsChartW, kRunsChartH,
                      [r](cairo_t* cr) { draw_runs_profile(cr, *r, kRunsChartW, kRunsChartH); }});
  }
  plates.push_back({prefix + "runs-loss", "Where the time went",
                    "Time lost per sector to the line and to the skiing, per run.", kRunsChartW,
                    kRunsChartH,
                    [r](cairo_t* cr) { draw_runs_loss(cr, *r, kRunsChartW, kRunsChartH); }});
  if (!r->course.gates.empty()) {
    const int zoom_h = runs_gate_zoom_height(*r);
    plates.push_back({prefix + "runs-gates", "The gates up close",
                      "Each gate at true scale on a half-metre grid: the optimal line, each run "
                      "and where it crossed.",
                      kRunsChartW, zoom_h, [r, zoom_h](cairo_t* cr) {
                        draw_runs_gate_zoom(cr, *r, kRunsChartW, zoom_h);
                      }});
  }
  if (r->comparison) {
    plates.push_back({prefix + "runs-compare", "Head to head",
                      "Two chosen runs against each other (--compare): B's time minus A's along "
                      "the course and per sector.",
                      kRunsChartW, kRunsChartH,
                      [r](cairo_t* cr) { draw_runs_compare(cr, *r, kRunsChartW, kRunsChartH); }});
  }
  return plates;
}

}  // namespace optiline::render
