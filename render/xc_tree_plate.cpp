// The XC tree plate: the bounding-rectangle tree, the search boxes and the bound history.
#include "render/xc_plate_parts.hpp"

#include <algorithm>
#include <cmath>

namespace optiline::render::xc_parts {
namespace {

/** A lat/lon box as the quadrilateral of its four corners (exact enough at plate scale). */
void box_path(cairo_t* c, const MapView& v, const model::XcBox& b) {
  double x = 0, y = 0;
  v.to_px(b.lat_min, b.lon_min, x, y);
  cairo_move_to(c, x, y);
  v.to_px(b.lat_min, b.lon_max, x, y);
  cairo_line_to(c, x, y);
  v.to_px(b.lat_max, b.lon_max, x, y);
  cairo_line_to(c, x, y);
  v.to_px(b.lat_max, b.lon_min, x, y);
  cairo_line_to(c, x, y);
  cairo_close_path(c);
}

/** Strokes the current path of boxes, adding what it covers (canvas px) to `drawn`. */
void stroke_boxes(cairo_t* cr, Box& drawn) {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  cairo_stroke_extents(cr, &x0, &y0, &x1, &y1);
  cairo_user_to_device(cr, &x0, &y0);
  cairo_user_to_device(cr, &x1, &y1);
  if (x1 > x0 && y1 > y0) {
    drawn = {std::min(drawn.x0, x0), std::min(drawn.y0, y0), std::max(drawn.x1, x1),
             std::max(drawn.y1, y1)};
  }
  cairo_stroke(cr);
}

/** Records the boxes' drawing as a piece of the plate for layout tests: the panel's title and
 *  its scale bar must keep off it (the scale bar's white box covered box outlines). */
void record_boxes(const Box& drawn) {
  if (drawn.x1 <= drawn.x0) return;
  FurnitureScope furniture("box drawing");
  furniture.include(drawn);
}

/** Room kept free of boxes inside a map panel: the title band at the top and the scale bar's
 *  band at the bottom, px. The boxes bound the track, so fitting the track between the bands
 *  keeps every box outline clear of the title and the scale box. */
constexpr double kTitleBandPx = 34, kScaleBandPx = 46;

/** The part of a panel the track (and so every box) is fitted into. */
Frame plot_area(const Frame& panel) {
  return {panel.x, panel.y + kTitleBandPx, panel.w, panel.h - kTitleBandPx - kScaleBandPx};
}

/** Tree panel (`f`): up to four levels of the rectangle tree, spread over the recorded depth,
 *  drawn in the view `v` of the panel's plot area. */
void draw_tree_levels_panel(cairo_t* cr, const XcScore& s, const MapView& v, const Frame& f) {
  const auto& trace = s.search;
  panel_fill(cr, f);
  std::vector<LegendItem> items;
  Box drawn{1e300, 1e300, -1e300, -1e300};
  {
    ClipTo clip(cr, f);
    draw_track(cr, v, s, 1.2, false, 0.8);
    if (trace && !trace->tree_levels.empty()) {
      const std::size_t depth = trace->tree_levels.size();
      std::vector<std::size_t> levels;
      for (std::size_t k : {std::size_t{1}, depth / 3, (2 * depth) / 3, depth - 1}) {
        k = std::min(k, depth - 1);
        if (levels.empty() || k > levels.back()) levels.push_back(k);
      }
      const Rgb level_colors[] = {
          {0.10, 0.30, 0.70}, {0.05, 0.50, 0.50}, {0.55, 0.35, 0.05}, {0.75, 0.10, 0.45}};
      for (std::size_t li = 0; li < levels.size(); ++li) {
        const auto& boxes = trace->tree_levels[levels[li]];
        const MarkStyle m{level_colors[li % 4], LegendMark::kHollowBox,
                          li == 0 ? 2.4 : 1.6 - 0.25 * static_cast<double>(li)};
        for (const auto& b : boxes) box_path(cr, v, b);
        set_color(cr, m.color, 0.06);
        cairo_fill_preserve(cr);
        set_color(cr, m.color, 0.85);
        cairo_set_line_width(cr, m.width);
        stroke_boxes(cr, drawn);
        items.emplace_back(
            "level " + std::to_string(levels[li]) + ": " + std::to_string(boxes.size()) + " boxes",
            m);
      }
    }
  }
  record_boxes(drawn);
  frame_border(cr, f);
  draw_label(cr, f.x + 12, f.y + 18, "Rectangle tree (each box bounds a run of fixes)",
             {13, true, palette::kInk}, HAlign::kLeft, VAlign::kMiddle);
  draw_legend_row(cr, f.x + 4, f.y + f.h + 20, items);
  draw_scale_bar(cr, f.x + 16, f.y + f.h - 12, v.px_per_km, 160, "km");
}

/** Search panel (`f`): the boxes of the sampled B&B nodes, pruned under expanded, solutions on
 *  top, drawn in the view `v` of the panel's plot area. */
void draw_search_boxes_panel(cairo_t* cr, const XcScore& s, const MapView& v, const Frame& f) {
  const MarkStyle expanded{palette::kReference, LegendMark::kHollowBox, 1.0};
  const MarkStyle pruned{palette::kAccent, LegendMark::kHollowBox, 1.0};
  const MarkStyle solution{palette::kBest, LegendMark::kHollowBox, 1.8};
  panel_fill(cr, f);
  Box drawn{1e300, 1e300, -1e300, -1e300};
  {
    ClipTo clip(cr, f);
    draw_track(cr, v, s, 1.2, false, 0.8);
    if (s.search) {
      using model::XcNodeOutcome;
      for (const XcNodeOutcome o :
           {XcNodeOutcome::kPruned, XcNodeOutcome::kExpanded, XcNodeOutcome::kSolution}) {
        const MarkStyle& m = o == XcNodeOutcome::kPruned     ? pruned
                             : o == XcNodeOutcome::kSolution ? solution
                                                             : expanded;
        for (const auto& n : s.search->nodes) {
          if (n.outcome != o) continue;
          for (const auto& b : n.boxes) box_path(cr, v, b);
        }
        set_color(cr, m.color, 0.03);
        cairo_fill_preserve(cr);
        set_color(cr, m.color, o == XcNodeOutcome::kSolution ? 0.95 : 0.85);
        cairo_set_line_width(cr, m.width);
        stroke_boxes(cr, drawn);
      }
    }
    draw_solution(cr, v, s.best, mark::kLegs, nullptr, 0);
  }
  record_boxes(drawn);
  frame_border(cr, f);
  draw_label(cr, f.x + 12, f.y + 18, "Branch and bound: boxes of the search nodes",
             {13, true, palette::kInk}, HAlign::kLeft, VAlign::kMiddle);
  draw_legend_row(cr, f.x + 4, f.y + f.h + 20,
                  {{"expanded", expanded},
                   {"pruned (bound ≤ best so far)", pruned},
                   {"solution node", solution},
                   {"best solution", mark::kLegs}});
}

/** Bound panel: the upper bound closing in on the incumbent, against nodes expanded. */
void draw_bound_history_panel(cairo_t* cr, const XcScore& s, const Frame& frame) {
  const auto& trace = s.search;
  const MarkStyle bound{palette::kReference, LegendMark::kLine, 2.2};
  const MarkStyle incumbent{palette::kBest, LegendMark::kLine, 2.2};
  Axes a;
  a.frame = frame;
  double n_max = 1, v_lo = 0, v_hi = 1;
  const bool has_history = trace && !trace->bound_history.empty();
  if (has_history) {
    v_lo = 1e300, v_hi = -1e300;
    for (const auto& b : trace->bound_history) {
      n_max = std::max(n_max, static_cast<double>(b.node));
      v_lo = std::min({v_lo, b.incumbent, b.upper_bound});
      v_hi = std::max({v_hi, b.incumbent, b.upper_bound});
    }
  }
  double n_lo = 0;
  nice_range(n_lo, n_max, 8);
  nice_range(v_lo, v_hi, 4);
  a.x_min = 0, a.x_max = n_max, a.y_min = v_lo, a.y_max = v_hi;
  AxesStyle st;
  st.x_label = "branch-and-bound nodes expanded";
  st.y_label = "points";
  st.y_ticks = 4;
  draw_axes(cr, a, st);
  if (!has_history) {
    draw_label(cr, a.frame.x + 20, a.frame.y + 20, "No bound history in this trace",
               {13, true, palette::kMuted}, HAlign::kLeft, VAlign::kTop);
    return;
  }
  {
    ClipTo clip(cr, a.frame);
    for (const MarkStyle* m : {&bound, &incumbent}) {
      bool first = true;
      for (const auto& b : trace->bound_history) {
        const double x = a.px(static_cast<double>(b.node));
        const double y = a.py(m == &bound ? b.upper_bound : b.incumbent);
        if (first)
          cairo_move_to(cr, x, y);
        else
          cairo_line_to(cr, x, y);
        first = false;
      }
      use_line_style(cr, *m);
      cairo_stroke(cr);
    }
  }
  draw_legend(cr, a.frame.x + a.frame.w - 10, a.frame.y + 8,
              {{"upper bound", bound}, {"best score found (incumbent)", incumbent}}, true);
}

}  // namespace

/** Bounding-rectangle tree levels and the boxes the branch and bound expanded vs pruned. */
void draw_xc_tree(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  std::size_t expanded = 0, pruned = 0, solutions = 0;
  if (s.search) {
    for (const auto& n : s.search->nodes) {
      if (n.outcome == model::XcNodeOutcome::kExpanded)
        ++expanded;
      else if (n.outcome == model::XcNodeOutcome::kPruned)
        ++pruned;
      else
        ++solutions;
    }
  }
  draw_plate_header(
      cr, width_px, height_px, "Bounding-rectangle tree and branch and bound: " + pilot_line(s),
      "left: boxes of the rectangle tree over the track; right: B&B nodes (sampled: " +
          std::to_string(expanded) + " expanded, " + std::to_string(pruned) + " pruned, " +
          std::to_string(solutions) + " solutions, of " + std::to_string(s.nodes) +
          " expanded in all)");
  const double gap = 30;
  const double pw = (width_px - 48.0 - gap) / 2;
  const Frame left{24, 84, pw, 540}, right{24 + pw + gap, 84, pw, 540};
  const auto proj = LocalProjection::centred_on(s.track.lat, s.track.lon);
  const MapView lv = fit_view(proj, plot_area(left), s.track.lat, s.track.lon, 0.04);
  MapView rv = lv;
  rv.frame = plot_area(right);
  draw_tree_levels_panel(cr, s, lv, left);
  draw_search_boxes_panel(cr, s, rv, right);
  draw_bound_history_panel(cr, s, {100, 690, width_px - 140.0, height_px - 690.0 - 60});
}

}  // namespace optiline::render::xc_parts
