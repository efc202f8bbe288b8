// The slope profile of a terrain course with runs: the ground's height and grade along the
// optimal line and along each run (render/README.md §Terrain).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/run_plate_parts.hpp"
#include "render/run_plates.hpp"
#include "render/terrain_map.hpp"

namespace optiline::render {

using model::SkiResult;
using namespace run_parts;

namespace {

/** A line over the ground: distance down the fall line, absolute height and the grade of the
 *  stretch ending there (degrees, + downhill), each stretch at least 2 m long horizontally so a
 *  GPS track's jitter does not make the grade. */
struct Profile {
  std::vector<double> y, height_m, grade_y, grade_deg;
};

Profile profile_of(const model::SkiTerrainGrid& g, const std::vector<double>& xs,
                   const std::vector<double>& ys) {
  Profile p;
  if (xs.empty()) return p;
  std::size_t from = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    p.y.push_back(ys[i]);
    p.height_m.push_back(g.base_m + grid_height(g, xs[i], ys[i]));
    const double run = std::hypot(xs[i] - xs[from], ys[i] - ys[from]);
    if (run >= 2.0 || (i + 1 == xs.size() && run > 0.5)) {
      const double drop = grid_height(g, xs[from], ys[from]) - grid_height(g, xs[i], ys[i]);
      p.grade_y.push_back(0.5 * (ys[i] + ys[from]));
      p.grade_deg.push_back(std::atan2(drop, run) * 180 / M_PI);
      from = i;
    }
  }
  return p;
}

}  // namespace

void draw_runs_profile(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Slope profile: " + r.course.name,
                    "the ground under each run and under the optimal line (black), from the "
                    "course's terrain: height above the datum (top) and the grade along the line "
                    "(bottom)");
  if (!r.terrain || !grid_usable(*r.terrain)) return;
  const auto& g = *r.terrain;
  std::vector<Profile> profiles;  // optimal line first, then the runs in the result's order
  {
    std::vector<double> xs, ys;
    for (const auto& n : r.line) xs.push_back(n.x), ys.push_back(n.y);
    profiles.push_back(profile_of(g, xs, ys));
  }
  for (const auto& run : r.runs) {
    std::vector<double> xs, ys;
    for (const auto& p : run.track) xs.push_back(p.x), ys.push_back(p.y);
    profiles.push_back(profile_of(g, xs, ys));
  }
  double h_lo = 1e300, h_hi = -1e300, s_lo = 0, s_hi = 1;
  for (const auto& p : profiles) {
    for (double h : p.height_m) h_lo = std::min(h_lo, h), h_hi = std::max(h_hi, h);
    for (double s : p.grade_deg) s_lo = std::min(s_lo, s), s_hi = std::max(s_hi, s);
  }
  if (!(h_hi >= h_lo)) h_lo = g.base_m, h_hi = g.base_m + 1;
  nice_range(h_lo, h_hi, 5);
  nice_range(s_lo, s_hi, 4);
  const auto legend = run_legend(r, true);
  const double right = right_margin(cr, legend);
  const double left = 90, top = 100, gap = 56, bottom = 64;
  const double plot_h = height_px - top - gap - bottom;
  Axes ah, as;
  ah.frame = {left, top, width_px - left - right, plot_h * 0.58};
  as.frame = {left, top + ah.frame.h + gap, ah.frame.w, plot_h * 0.42};
  for (Axes* a : {&ah, &as}) {
    a->x_min = std::min(r.course.start_y, r.course.finish_y);
    a->x_max = std::max(r.course.start_y, r.course.finish_y);
  }
  ah.y_min = h_lo, ah.y_max = h_hi;
  as.y_min = s_lo, as.y_max = s_hi;
  AxesStyle sh, ss;
  sh.y_label = "height (m)";
  sh.y_ticks = 5;
  ss.x_label = "y: distance down the fall line (m)";
  ss.y_label = "grade (°)";
  ss.y_ticks = 4;
  draw_axes(cr, ah, sh);
  draw_axes(cr, as, ss);
  auto plot = [&](const Axes& a, const std::vector<double>& x, const std::vector<double>& v,
                  const MarkStyle& style) {
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < x.size(); ++i) xs.push_back(a.px(x[i])), ys.push_back(a.py(v[i]));
    stroke_xy(cr, xs, ys, style);
  };
  for (const Axes* a : {&ah, &as}) {
    ClipTo clip(cr, a->frame);
    gate_verticals(cr, *a, r);
    const bool heights = a == &ah;
    for (std::size_t i = 1; i < profiles.size(); ++i) {
      const auto& p = profiles[i];
      plot(*a, heights ? p.y : p.grade_y, heights ? p.height_m : p.grade_deg, run_style(i - 1));
    }
    const auto& p = profiles.front();
    plot(*a, heights ? p.y : p.grade_y, heights ? p.height_m : p.grade_deg, kOptimalStyle);
  }
  gate_numbers(cr, ah, r);
  draw_legend(cr, width_px - 12.0, top, legend, true);
  draw_text(cr, width_px - 12.0, top + legend_size(cr, legend).h + 24,
            "grade over stretches of at least 2 m", {11, false, palette::kMuted}, HAlign::kRight,
            VAlign::kMiddle);
}

}  // namespace optiline::render
