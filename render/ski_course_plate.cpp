// The course plate: top view at true scale of the course, mesh and both lines.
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
namespace {

std::string course_subtitle(const SkiResult& r) {
  const auto& c = r.course;
  const std::string ground = r.terrain ? "terrain, mean grade " : "slope ";
  std::string s = ground + format_fixed(c.slope_deg, 1) + "°, μ " + format_fixed(c.mu, 3) + ", k " +
                  format_fixed(c.k, 4) + " 1/m · mesh " + std::to_string(r.mesh.columns) +
                  " columns × " + std::to_string(r.mesh.rows) + " rows (" +
                  std::to_string(r.mesh.rows_between) + " between key rows) · optimal " +
                  seconds(r.time_s) + ", " + kIdealShort + " " + seconds(r.no_elimination.time_s);
  return s;
}

}  // namespace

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
      {"mesh node (" + std::to_string(r.mesh.columns) + " per row)", palette::kMeshNode,
       LegendMark::kDot, 1.6},
      {"start", kStartMark},
  };
  // The legend lists only what is drawn: no optimal line when none is feasible.
  if (!r.time_s) lines.erase(lines.begin());
  if (r.terrain) {
    const HeightRange range = height_range(*r.terrain);
    lines.push_back({contour_legend_text(contour_interval(range.hi_m - range.lo_m)), kContourInk,
                     LegendMark::kLine, 1.3});
  }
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
  if (r.terrain) {
    draw_text(cr, side_x, ay + 42, "shaded relief, lit from the upper left",
              {11, false, palette::kMuted}, HAlign::kLeft, VAlign::kMiddle);
  }
  draw_text(cr, side_x, ay + 24, "top view at true scale; +x is the skier's right",
            {11, false, palette::kMuted}, HAlign::kLeft, VAlign::kMiddle);
}

}  // namespace optiline::render::ski_parts
