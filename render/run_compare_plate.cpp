// Two runs head to head (--compare A,B; src/coach/README.md §What coaches compare): run B's
// time minus run A's along the course, at each gate with its uncertainty, and per sector split
// into the line and the skiing as each run's own split is.
#include <algorithm>
#include <cmath>

#include "render/run_plate_parts.hpp"
#include "render/run_plates.hpp"
#include "render/ski_plates.hpp"

namespace optiline::render {
namespace {

using model::SkiResult;
using model::SkiRunComparison;
using namespace run_parts;

/** B's time minus A's at each row both runs crossed: (y, delta) pairs. */
std::vector<std::pair<double, double>> delta_trace(const SkiResult& r, const SkiRunComparison& c) {
  const auto& ra = r.runs[static_cast<std::size_t>(c.a)].rows;
  const auto& rb = r.runs[static_cast<std::size_t>(c.b)].rows;
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k < std::min(ra.size(), rb.size()); ++k)
    out.emplace_back(ra[k].y, rb[k].t_s - ra[k].t_s);
  return out;
}

/** The chart's value range: the trace and every gate's whisker. */
void delta_range(const SkiRunComparison& c, const std::vector<std::pair<double, double>>& trace,
                 double& lo, double& hi) {
  lo = 0, hi = 0;
  for (const auto& [y, d] : trace) lo = std::min(lo, d), hi = std::max(hi, d);
  for (const auto& g : c.gates) {
    const double bar = model::kNoiseSigmas * g.sigma_s.value_or(0);
    lo = std::min(lo, g.delta_s - bar);
    hi = std::max(hi, g.delta_s + bar);
  }
  if (hi - lo < 0.2) hi = lo + 0.2;
  nice_range(lo, hi, 6);
}

/** The trace, the zero line and a dot with whiskers at each gate (pale: within noise). */
void draw_trace(cairo_t* cr, const Axes& a, const SkiResult& r, const SkiRunComparison& c,
                const std::vector<std::pair<double, double>>& trace) {
  ClipTo clip(cr, a.frame);
  delta_background(cr, a, r);
  std::vector<double> xs, ys;
  for (const auto& [y, d] : trace) {
    xs.push_back(a.px(y));
    ys.push_back(a.py(d));
  }
  const Rgb col = run_color(static_cast<std::size_t>(c.b));
  stroke_xy(cr, xs, ys, run_style(static_cast<std::size_t>(c.b)));
  for (const auto& g : c.gates) {
    if (g.gate < 1 || g.gate > static_cast<int>(r.course.gates.size())) continue;
    const double x = a.px(r.course.gates[static_cast<std::size_t>(g.gate - 1)].y);
    if (g.sigma_s) error_bar(cr, a, x, g.delta_s, *g.sigma_s, palette::kInk);
    const bool noise = model::within_noise(g.delta_s, g.sigma_s);
    draw_marker(cr, x, a.py(g.delta_s), {noise ? palette::kMuted : col, LegendMark::kDot, 4.5});
  }
}

/** The table right of the chart: per sector and in all, B minus A with its standard error, and
 *  the split of the whole run into the line and the skiing. */
void draw_table(cairo_t* cr, double tx, double ty, const SkiResult& r, const SkiRunComparison& c) {
  draw_text(cr, tx, ty, "B against A, per sector", {14, true, palette::kInk});
  ty += 8;
  const TextStyle row{12, false, palette::kInk}, bold{12, true, palette::kInk};
  for (const auto& s : c.sectors) {
    ty += 20;
    draw_text(cr, tx, ty, s.from + "–" + s.to, row);
    draw_text(cr, tx + 330, ty, signed_secs_sigma(s.delta_s, s.sigma_s), bold, HAlign::kRight);
  }
  ty += 26;
  draw_text(cr, tx, ty, "whole run", bold);
  draw_text(cr, tx + 330, ty, signed_secs_sigma(c.time_s, c.time_sigma_s), bold, HAlign::kRight);
  const auto& ra = r.runs[static_cast<std::size_t>(c.a)];
  const auto& rb = r.runs[static_cast<std::size_t>(c.b)];
  if (ra.line_s && rb.line_s && ra.execution_s && rb.execution_s) {
    auto sigma = [](const std::optional<double>& x, const std::optional<double>& y) {
      return x && y ? std::optional(std::hypot(*x, *y)) : std::nullopt;
    };
    ty += 22;
    draw_text(cr, tx, ty, "of it, the line", row);
    draw_text(cr, tx + 330, ty,
              signed_secs_sigma(*rb.line_s - *ra.line_s, sigma(ra.line_sigma_s, rb.line_sigma_s)),
              row, HAlign::kRight);
    ty += 20;
    draw_text(cr, tx, ty, "the skiing", row);
    draw_text(cr, tx + 330, ty,
              signed_secs_sigma(*rb.execution_s - *ra.execution_s,
                                sigma(ra.execution_sigma_s, rb.execution_sigma_s)),
              row, HAlign::kRight);
  }
}

}  // namespace

void draw_runs_compare(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  if (!r.comparison) return;
  const SkiRunComparison& c = *r.comparison;
  draw_plate_header(cr, width_px, height_px,
                    "Head to head: B " + c.b_label + " against A " + c.a_label,
                    "B's time minus A's at the same distance down the course; rising: B loses "
                    "time to A; whiskers: ± 2 standard errors; grey dots: within noise");
  const auto trace = delta_trace(r, c);
  double lo = 0, hi = 0;
  delta_range(c, trace, lo, hi);
  const Axes a = fall_line_axes(cr, r, width_px, height_px, 380, lo, hi, "B behind A (s)");
  draw_trace(cr, a, r, c, trace);
  gate_numbers(cr, a, r);
  draw_table(cr, width_px - 360.0, 110, r, c);
}

}  // namespace optiline::render
