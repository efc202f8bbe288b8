// The speed-and-time plate: speed and elapsed time of both lines along the fall line.
#include "render/ski_plate_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"

namespace optiline::render::ski_parts {
namespace {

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

/** The speed panel above the elapsed-time panel, sharing the fall-line axis, left of the split
 *  table. */
struct SpeedPanels {
  Axes speed, time;
};

/** The two panels' frames and ranges: both lines' speeds and times, widened to nice ticks. */
SpeedPanels speed_panels(const SkiResult& r, double right, int height_px) {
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
  // Below the header, a gap for the speed panel's tick labels and the legend row, a bottom
  // margin for the axis title; the speed panel (what a coach reads first) takes 33 parts of the
  // height left to the time panel's 29.
  constexpr double kLeft = 90, kTop = 100, kGap = 70, kBottom = 70;
  const double panels_h = height_px - kTop - kGap - kBottom;
  const double speed_h = panels_h * 33 / 62;
  Axes speed;
  speed.frame = {kLeft, kTop, right - kLeft, speed_h};
  speed.x_min = y_lo, speed.x_max = y_hi, speed.y_min = v_lo, speed.y_max = v_hi;
  Axes time = speed;
  time.frame = {kLeft, kTop + speed_h + kGap, right - kLeft, panels_h - speed_h};
  time.y_min = t_lo, time.y_max = t_hi;
  return {speed, time};
}

/** Both panels: axes, gate markers, both lines, the gate splits and the legend between them. */
void draw_speed_panels(cairo_t* cr, const SkiResult& r, const SpeedPanels& p) {
  const Axes &speed = p.speed, &time = p.time;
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
      set_color(cr, palette::kPaper);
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
}

/** The split table right of the panels: what a coach reads first. */
void draw_split_table(cairo_t* cr, const SkiResult& r, double right, int width_px, int height_px) {
  // Columns as wide as their widest cell, so no two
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

}  // namespace

/** Speed and elapsed time against distance down the fall line, both lines, gate splits. */
void draw_ski_speed(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Speed and elapsed time: " + r.course.name,
                    std::string("along the fall line: optimal line (with turn losses) vs the ") +
                        kIdealNote + "; speed steps down where a turn costs speed");
  const double right = width_px - 300.0;
  draw_speed_panels(cr, r, speed_panels(r, right, height_px));
  draw_split_table(cr, r, right, width_px, height_px);
}

}  // namespace optiline::render::ski_parts
