#include "render/ski_sweep_plate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/cairo/draw.hpp"

namespace optiline::render {
namespace {

using model::SkiSweep;
using model::SkiSweepVariant;

/** Sweep plate canvas, px. */
constexpr int kSkiSweepW = 1400, kSkiSweepH = 900;

constexpr std::size_t kMaxLegendSeries = 12;

/** Variants grouped by the values of every axis but the first, in sweep order. */
std::vector<std::pair<std::string, std::vector<const SkiSweepVariant*>>> series_of(
    const SkiSweep& s) {
  std::vector<std::pair<std::string, std::vector<const SkiSweepVariant*>>> out;
  std::map<std::vector<double>, std::size_t> at;
  for (const auto& v : s.variants) {
    const std::vector<double> rest(v.values.begin() + (v.values.empty() ? 0 : 1), v.values.end());
    auto [it, fresh] = at.emplace(rest, out.size());
    if (fresh) {
      std::string label;
      for (std::size_t a = 1; a < s.axes.size(); ++a) {
        label += (a > 1 ? ", " : "") + s.axes[a].pointer + " = " + format_fixed(v.values[a], 3);
      }
      out.push_back({label, {}});
    }
    out[it->second].second.push_back(&v);
  }
  for (auto& [label, vs] : out) {
    std::stable_sort(vs.begin(), vs.end(),
                     [](const auto* a, const auto* b) { return a->values[0] < b->values[0]; });
  }
  return out;
}

void draw_panel(cairo_t* cr, const SkiSweep& s, const Frame& f, const std::string& y_label,
                const std::optional<double> SkiSweepVariant::*field, int decimals, bool label_min) {
  const auto series = series_of(s);
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (const auto& v : s.variants) {
    if (v.values.empty()) continue;
    x_lo = std::min(x_lo, v.values[0]);
    x_hi = std::max(x_hi, v.values[0]);
    if (const auto& y = v.*field) {
      y_lo = std::min(y_lo, *y);
      y_hi = std::max(y_hi, *y);
    }
  }
  if (x_lo > x_hi) x_lo = 0, x_hi = 1;
  if (y_lo > y_hi) y_lo = 0, y_hi = 1;
  const double pad = std::max(y_hi - y_lo, 0.01 * std::abs(y_hi) + 1e-9) * 0.08;
  y_lo -= pad;
  y_hi += pad;
  nice_range(y_lo, y_hi, 6);
  Axes a;
  a.frame = f;
  const double xpad = x_hi > x_lo ? 0.03 * (x_hi - x_lo) : 0.5;
  a.x_min = x_lo - xpad;
  a.x_max = x_hi + xpad;
  a.y_min = y_lo;
  a.y_max = y_hi;
  AxesStyle st;
  st.x_label = s.axes.empty() ? "" : s.axes[0].pointer + " (value in the course file)";
  st.y_label = y_label;
  draw_axes(cr, a, st);
  {
    const ClipTo clip(cr, a.frame);
    for (std::size_t k = 0; k < series.size(); ++k) {
      const Rgb color =
          series.size() == 1
              ? palette::kBest
              : colormap(static_cast<double>(k) / static_cast<double>(series.size() - 1));
      bool open = false;
      for (const auto* v : series[k].second) {
        const auto& y = v->*field;
        if (!y) {
          open = false;
          continue;
        }
        if (open) {
          cairo_line_to(cr, a.px(v->values[0]), a.py(*y));
        } else {
          cairo_move_to(cr, a.px(v->values[0]), a.py(*y));
        }
        open = true;
      }
      set_color(cr, color);
      cairo_set_line_width(cr, 2.2);
      cairo_stroke(cr);
      for (const auto* v : series[k].second) {
        const double x = a.px(v->values[0]);
        if (const auto& y = v->*field) {
          cairo_arc(cr, x, a.py(*y), 3.5, 0, 2 * M_PI);
          set_color(cr, color);
          cairo_fill(cr);
        } else {  // no value: a cross on the bottom edge
          set_color(cr, palette::kAccent);
          cairo_set_line_width(cr, 2);
          const double yb = a.frame.y + a.frame.h - 8;
          cairo_move_to(cr, x - 5, yb - 5);
          cairo_line_to(cr, x + 5, yb + 5);
          cairo_move_to(cr, x - 5, yb + 5);
          cairo_line_to(cr, x + 5, yb - 5);
          cairo_stroke(cr);
        }
      }
    }
  }
  // The shortest time of a single series is labelled: what a course setter looks for.
  if (label_min && series.size() == 1) {
    const SkiSweepVariant* best = nullptr;
    for (const auto* v : series[0].second) {
      if ((v->*field) && (!best || *(v->*field) < *(best->*field))) best = v;
    }
    if (best) {
      const double x = a.px(best->values[0]);
      const bool right_half = x > a.frame.x + a.frame.w / 2;
      draw_label(cr, x + (right_half ? -8 : 8), a.py(*(best->*field)) - 16,
                 "shortest " + format_fixed(*(best->*field), decimals) + " s at " +
                     format_fixed(best->values[0], 3),
                 {12, true, palette::kBest}, right_half ? HAlign::kRight : HAlign::kLeft,
                 VAlign::kMiddle);
    }
  }
}

/** Two panels against the first axis's value: best time (top) and maximum speed (bottom), one
 *  series per combination of the other axes' values; invalid or infeasible variants are gaps,
 *  marked on the axis. */
void draw_ski_sweep(cairo_t* cr, const SkiSweep& s, int width_px, int height_px) {
  std::size_t invalid = 0, infeasible = 0;
  for (const auto& v : s.variants) {
    if (!v.error.empty()) {
      ++invalid;
    } else if (!v.time_s) {
      ++infeasible;
    }
  }
  std::string subtitle = std::to_string(s.variants.size()) + " variants";
  for (std::size_t a = 1; a < s.axes.size(); ++a) {
    subtitle += " · one line per " + s.axes[a].pointer;
  }
  if (invalid) subtitle += " · " + std::to_string(invalid) + " not a valid course";
  if (infeasible) subtitle += " · " + std::to_string(infeasible) + " without a feasible line";
  if (invalid || infeasible) subtitle += " (crosses on the axis)";
  draw_plate_header(cr, width_px, height_px, "Course sweep: " + s.course, subtitle);
  const double left = 100, top = 100, gap = 90;
  const auto series = series_of(s);
  const double legend_w = series.size() > 1 ? 300 : 0;
  const double w = width_px - left - 60 - legend_w;
  const double h = (height_px - top - gap - 70) / 2.0;
  draw_panel(cr, s, {left, top, w, h}, "best time (s)", &SkiSweepVariant::time_s, 3, true);
  draw_panel(cr, s, {left, top + h + gap, w, h}, "maximum speed (m/s)",
             &SkiSweepVariant::max_speed_mps, 2, false);
  if (series.size() > 1) {
    std::vector<LegendItem> items;
    for (std::size_t k = 0; k < series.size() && k < kMaxLegendSeries; ++k) {
      items.push_back({series[k].first,
                       colormap(static_cast<double>(k) / static_cast<double>(series.size() - 1)),
                       LegendMark::kLine, 2.2});
    }
    if (series.size() > kMaxLegendSeries) {
      items.push_back({"... " + std::to_string(series.size() - kMaxLegendSeries) + " more",
                       palette::kMuted, LegendMark::kDot, 3});
    }
    draw_legend(cr, width_px - 20.0, top, items, true);
  }
}

}  // namespace

Plate ski_sweep_plate(const SkiSweep& sweep) {
  auto shared = std::make_shared<const SkiSweep>(sweep);
  return {"ski-sweep",
          "Course sweep",
          "Best time and maximum speed of the optimal line against the swept course field.",
          kSkiSweepW,
          kSkiSweepH,
          [shared](cairo_t* cr) { draw_ski_sweep(cr, *shared, kSkiSweepW, kSkiSweepH); }};
}

}  // namespace optiline::render
