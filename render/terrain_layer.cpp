// The terrain under a top view: shaded relief and labelled contours (terrain_map.hpp,
// render/README.md §Terrain).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/cairo/cairo_handles.hpp"
#include "render/terrain_map.hpp"

namespace optiline::render {
namespace {

/** Contour heights: small, in a darker brown than the lines (5:1 on the relief's paler cells). */
constexpr TextStyle kContourLabelStyle{10, false, {0.42, 0.27, 0.13}};

bool line_meets(const Box& b, const CanvasLine& l) {
  if (l.xs.size() == 1) return segment_meets(b, l.xs[0], l.ys[0], l.xs[0], l.ys[0]);
  for (std::size_t i = 0; i + 1 < l.xs.size(); ++i) {
    if (segment_meets(b, l.xs[i], l.ys[i], l.xs[i + 1], l.ys[i + 1])) return true;
  }
  return false;
}

/** The relief as an image of one pixel per grid node, painted bilinearly over the grid's
 *  extent: node (c, r) at course (x0 + c dx, y0 + r dy), i.e. canvas column r and row c. */
void paint_relief(cairo_t* cr, const Axes& a, const model::SkiTerrainGrid& g) {
  const HeightRange range = height_range(g);
  const double span = range.hi_m > range.lo_m ? range.hi_m - range.lo_m : 1;
  const SurfacePtr img = own_surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.rows, g.cols),
                                     "cairo_image_surface_create (terrain relief)");
  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  for (int c = 0; c < g.cols; ++c) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(c) * stride);
    for (int r = 0; r < g.rows; ++r) {
      const Rgb col = relief_color((node_height(g, c, r) - range.lo_m) / span, hillshade(g, c, r));
      auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(v * 255)); };
      row[r] = 0xff000000u | byte(col.r) << 16 | byte(col.g) << 8 | byte(col.b);
    }
  }
  cairo_surface_mark_dirty(img.get());
  SavedState saved(cr);
  const double gx0 = a.px(g.y0_m), gx1 = a.px(g.y0_m + (g.rows - 1) * g.dy_m);
  const double gy0 = a.py(g.x0_m), gy1 = a.py(g.x0_m + (g.cols - 1) * g.dx_m);
  cairo_rectangle(cr, std::min(gx0, gx1), std::min(gy0, gy1), std::abs(gx1 - gx0),
                  std::abs(gy1 - gy0));
  cairo_clip(cr);
  // Pixel centres on the nodes: pixel r spans [r - 1/2, r + 1/2] node steps.
  const double sx = (a.px(g.y0_m + g.dy_m) - gx0), sy = (a.py(g.x0_m + g.dx_m) - gy0);
  cairo_translate(cr, gx0 - 0.5 * sx, gy0 - 0.5 * sy);
  cairo_scale(cr, sx, sy);
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_BILINEAR);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_paint(cr);
}

std::string level_text(double level_m) {
  return format_fixed(level_m, level_m == std::round(level_m) ? 0 : 1);
}

}  // namespace

std::string contour_legend_text(double interval_m) {
  const int decimals = interval_m == std::round(interval_m) ? 0 : 1;
  return "contours every " + format_fixed(interval_m, decimals) + " m, labelled every " +
         format_fixed(5 * interval_m, decimals) + " m";
}

TerrainLayer draw_terrain_top_view(cairo_t* cr, const Axes& a, const model::SkiTerrainGrid& g,
                                   const std::vector<CanvasLine>& avoid,
                                   const std::vector<CanvasLine>& marks) {
  TerrainLayer layer;
  if (!grid_usable(g)) return layer;
  paint_relief(cr, a, g);
  const HeightRange range = height_range(g);
  layer.interval_m = contour_interval(range.hi_m - range.lo_m);
  const auto lines = trace_contours(g, layer.interval_m);
  {
    SavedState saved(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const bool index : {false, true}) {  // index contours over the others
      for (const auto& l : lines) {
        if (l.index != index) continue;
        for (std::size_t i = 0; i < l.xs.size(); ++i) {
          const double px = a.px(l.ys[i]), py = a.py(l.xs[i]);
          if (i == 0)
            cairo_move_to(cr, px, py);
          else
            cairo_line_to(cr, px, py);
        }
      }
      set_color(cr, kContourInk, index ? 0.9 : 0.55);
      cairo_set_line_width(cr, index ? 1.3 : 0.7);
      cairo_stroke(cr);
    }
  }
  // Labels on the index contours, at most one per 320 px of line, off the lines and marks.
  const TextStyle& style = kContourLabelStyle;
  const Box frame = box_of(a.frame);
  for (const auto& l : lines) {
    if (!l.index) continue;
    const std::string text = level_text(l.level_m);
    const double w = text_width(cr, text, style) + 6, h = 13;
    double since = 1e9, along = 0;  // px since the last label, along the line
    for (std::size_t i = 1; i < l.xs.size(); ++i) {
      const double px = a.px(l.ys[i]), py = a.py(l.xs[i]);
      along += std::hypot(px - a.px(l.ys[i - 1]), py - a.py(l.xs[i - 1]));
      if (along < 40 || since + along < 320) continue;
      const Box b{px - w / 2, py - h / 2, px + w / 2, py + h / 2};
      const Box grown{b.x0 - 6, b.y0 - 6, b.x1 + 6, b.y1 + 6};
      if (!frame.contains(grown)) continue;
      if (std::any_of(layer.labels.begin(), layer.labels.end(),
                      [&](const ContourLabel& o) { return o.box.overlaps(grown); }))
        continue;
      if (std::any_of(avoid.begin(), avoid.end(),
                      [&](const CanvasLine& c) { return line_meets(grown, c); }) ||
          std::any_of(marks.begin(), marks.end(),
                      [&](const CanvasLine& c) { return line_meets(grown, c); }))
        continue;
      layer.labels.push_back({text, px, py, b});
      since = -along;
    }
  }
  return layer;
}

std::vector<Box> TerrainLayer::boxes() const {
  std::vector<Box> out;
  for (const auto& l : labels) out.push_back(l.box);
  return out;
}

void draw_contour_labels(cairo_t* cr, const TerrainLayer& layer) {
  for (const auto& l : layer.labels) {
    set_color(cr, palette::kPaper, 0.8);
    cairo_rectangle(cr, l.box.x0, l.box.y0, l.box.x1 - l.box.x0, l.box.y1 - l.box.y0);
    cairo_fill(cr);
    draw_text(cr, l.x, l.y, l.text, kContourLabelStyle, HAlign::kCenter, VAlign::kMiddle);
  }
}

}  // namespace optiline::render
