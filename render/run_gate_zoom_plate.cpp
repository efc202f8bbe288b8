// The gates up close (src/coach/README.md §What coaches compare): each gate in its own panel,
// 6 m square at true scale on a half-metre grid, with the optimal line, every run's path and
// where each run crossed the gate line, so half a metre between two lines is 20 px apart.
#include <algorithm>
#include <cmath>

#include "render/run_plate_parts.hpp"
#include "render/run_plates.hpp"
#include "render/ski_plates.hpp"

namespace optiline::render {
namespace {

using model::SkiCourseEcho;
using model::SkiResult;
using namespace run_parts;

/** Panels per row, the side of a panel's window and its grid step, m. */
constexpr int kZoomColumns = 5;
constexpr double kZoomSideM = 6, kGridM = 0.5;
/** A panel's square, the text under it (one line per run listed), px. */
constexpr double kPanelPx = 240, kPanelGapPx = 26, kPanelTextLines = 4, kLinePx = 17;
constexpr double kZoomTopPx = 100;

int zoom_rows(const SkiResult& r) {
  const int n = static_cast<int>(r.course.gates.size());
  return std::max(1, (n + kZoomColumns - 1) / kZoomColumns);
}

double panel_block_px() { return kPanelPx + 30 + kPanelTextLines * kLinePx + kPanelGapPx; }

/** The window of gate gi: x across (canvas right), y down the slope (canvas down), centred on
 *  the span of the pole and every run's crossing, the pole kept 0.5 m inside the edge. */
Axes gate_window(const SkiResult& r, std::size_t gi, double left_px, double top_px) {
  const model::SkiGate& g = r.course.gates[gi];
  double lo = g.x, hi = g.x;
  for (const auto& run : r.runs) {
    if (gi >= run.gates.size()) continue;
    lo = std::min(lo, run.gates[gi].x_m);
    hi = std::max(hi, run.gates[gi].x_m);
  }
  const double half = kZoomSideM / 2;
  const double cx = std::clamp((lo + hi) / 2, g.x - half + 0.5, g.x + half - 0.5);
  Axes a;
  a.frame = {left_px, top_px, kPanelPx, kPanelPx};
  a.x_min = cx - half;
  a.x_max = cx + half;
  a.y_min = g.y - half;
  a.y_max = g.y + half;
  a.y_down = true;
  return a;
}

/** The half-metre grid (metre lines darker) and the panel's border. */
void draw_grid(cairo_t* cr, const Axes& a) {
  set_color(cr, palette::kPanel);
  cairo_rectangle(cr, a.frame.x, a.frame.y, a.frame.w, a.frame.h);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1);
  const double x0 = std::ceil(a.x_min / kGridM) * kGridM, y0 = std::ceil(a.y_min / kGridM) * kGridM;
  for (int pass = 0; pass < 2; ++pass) {  // half metres first, whole metres over them
    for (double x = x0; x <= a.x_max + 1e-9; x += kGridM) {
      if ((std::fmod(std::abs(x) + 1e-9, 1.0) < 1e-6) != (pass == 1)) continue;
      set_color(cr, pass ? palette::kMuted : palette::kGrid, pass ? 0.45 : 1);
      cairo_move_to(cr, std::round(a.px(x)) + 0.5, a.frame.y);
      cairo_line_to(cr, std::round(a.px(x)) + 0.5, a.frame.y + a.frame.h);
      cairo_stroke(cr);
    }
    for (double y = y0; y <= a.y_max + 1e-9; y += kGridM) {
      if ((std::fmod(std::abs(y) + 1e-9, 1.0) < 1e-6) != (pass == 1)) continue;
      set_color(cr, pass ? palette::kMuted : palette::kGrid, pass ? 0.45 : 1);
      cairo_move_to(cr, a.frame.x, std::round(a.py(y)) + 0.5);
      cairo_line_to(cr, a.frame.x + a.frame.w, std::round(a.py(y)) + 0.5);
      cairo_stroke(cr);
    }
  }
}

/** The gate line and the tolerance (how far inside the pole still passes). */
void draw_gate(cairo_t* cr, const Axes& a, const model::SkiGate& g, double tolerance_m) {
  set_color(cr, pole_color(g.pass), 0.3);
  cairo_set_line_width(cr, 7);
  cairo_move_to(cr, a.px(g.line_x_min), a.py(g.y));
  cairo_line_to(cr, a.px(g.line_x_max), a.py(g.y));
  cairo_stroke(cr);
  if (g.pass != model::SkiGatePass::kThrough && tolerance_m > 0) {
    const double inside =
        g.pass == model::SkiGatePass::kRight ? g.x - tolerance_m : g.x + tolerance_m;
    const double dash[] = {2, 2};
    SavedState saved(cr);
    cairo_set_dash(cr, dash, 2, 0);
    set_color(cr, pole_color(g.pass));
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, a.px(inside), a.py(g.y) - 9);
    cairo_line_to(cr, a.px(inside), a.py(g.y) + 9);
    cairo_stroke(cr);
  }
}

/** The optimal line and every run's path in the window, and each run's crossing as a dot. */
void draw_lines(cairo_t* cr, const Axes& a, const SkiResult& r, std::size_t gi) {
  ClipTo clip(cr, a.frame);
  std::vector<double> xs, ys;
  for (const auto& n : r.line) {
    xs.push_back(a.px(n.x));
    ys.push_back(a.py(n.y));
  }
  stroke_xy(cr, xs, ys, {palette::kPaper, LegendMark::kLine, kOptimalStyle.width + 2});
  stroke_xy(cr, xs, ys, kOptimalStyle);
  for (std::size_t i : rank_order(r)) {
    xs.clear();
    ys.clear();
    for (const auto& p : r.runs[i].track) {
      xs.push_back(a.px(p.x));
      ys.push_back(a.py(p.y));
    }
    stroke_xy(cr, xs, ys, run_style(i));
  }
  for (std::size_t i : rank_order(r)) {
    if (gi >= r.runs[i].gates.size()) continue;
    const auto& g = r.runs[i].gates[gi];
    draw_marker(cr, a.px(g.x_m), a.py(r.course.gates[gi].y), {run_color(i), LegendMark::kDot, 3.5});
  }
  // The pole on top, as a ring, so a crossing at the pole leaves both visible.
  const auto& pole = r.course.gates[gi];
  draw_marker(cr, a.px(pole.x), a.py(pole.y), {pole_color(pole.pass), LegendMark::kRing, 6});
}

/** Under the panel: each run's distance from the pole (+ clear on the passing side). */
void draw_distances(cairo_t* cr, const Axes& a, const SkiResult& r, std::size_t gi) {
  double ty = a.frame.y + a.frame.h + 18;
  int shown = 0;
  for (std::size_t i : rank_order(r)) {
    if (gi >= r.runs[i].gates.size()) continue;
    const auto& g = r.runs[i].gates[gi];
    std::string text = model::run_label(r.runs[i]);
    std::string d =
        (g.pole_distance_m >= 0 ? "+" : "−") + format_fixed(std::abs(g.pole_distance_m), 2);
    if (g.pole_distance_sigma_m > 0) d += " ± " + format_fixed(g.pole_distance_sigma_m, 2);
    d += " m" + (g.status == "passed" ? std::string() : " " + g.status);
    if (++shown > kPanelTextLines) {
      draw_text(cr, a.frame.x, ty, "…", {11, false, palette::kMuted});
      break;
    }
    // The run's colour as a dot, the text in ink: several run colours are too light to read as
    // text on the panel (the label layout test asks 4.5:1).
    const TextStyle st{11, false, palette::kInk}, figure{11, true, palette::kInk};
    draw_marker(cr, a.frame.x + 4, ty - 4, {run_color(i), LegendMark::kDot, 3.5});
    const double room = a.frame.w - text_width(cr, d, figure) - 20;
    draw_text(cr, a.frame.x + 12, ty, fit_text(cr, text, st, room), st);
    draw_text(cr, a.frame.x + a.frame.w, ty, d, figure, HAlign::kRight);
    ty += kLinePx;
  }
}

}  // namespace

int runs_gate_zoom_height(const SkiResult& r) {
  return static_cast<int>(kZoomTopPx + zoom_rows(r) * panel_block_px() + 40);
}

void draw_runs_gate_zoom(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(
      cr, width_px, height_px, "The gates up close: " + r.course.name,
      "each gate 6 m square at true scale, skiing down the panel, on a 0.5 m grid; "
      "the optimal line in black, each run in its colour, a dot where it crossed, the "
      "pole a ring; from the pole: + clear on the passing side; dashed tick: the "
      "tolerance");
  const auto& gates = r.course.gates;
  const double step = (width_px - 60.0) / kZoomColumns;
  for (std::size_t gi = 0; gi < gates.size(); ++gi) {
    const double left = 30 + step * static_cast<double>(gi % kZoomColumns) + (step - kPanelPx) / 2;
    const double top = kZoomTopPx + 26 + panel_block_px() * static_cast<double>(gi / kZoomColumns);
    const Axes a = gate_window(r, gi, left, top);
    draw_grid(cr, a);
    {
      ClipTo clip(cr, a.frame);
      draw_gate(cr, a, gates[gi], r.gate_tolerance_m);
    }
    draw_lines(cr, a, r, gi);
    draw_text(cr, left, top - 8, "G" + std::to_string(gi + 1),
              {13, true, pole_color(gates[gi].pass)});
    draw_text(cr, left + kPanelPx, top - 8, "from the pole (m)", {10.5, false, palette::kMuted},
              HAlign::kRight);
    draw_distances(cr, a, r, gi);
  }
}

}  // namespace optiline::render
