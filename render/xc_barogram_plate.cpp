// The XC barogram plate: altitude against time with the scored points' times.
#include "render/xc_plate_parts.hpp"

#include <algorithm>
#include <cmath>

#include "model/xc_local_time.hpp"

namespace optiline::render::xc_parts {

/** Altitude against time with the turnpoint times. */
void draw_xc_barogram(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Barogram: " + pilot_line(s),
                    "altitude against UTC time; verticals mark the turnpoints and closing points "
                    "of the best solution (" +
                        solution_line(s.best) + ")");
  const auto& t = s.track;
  const std::size_t n = std::min(t.alt_m.size(), t.t_s.size());
  Axes a;
  a.frame = {100, 100, width_px - 400.0, height_px - 100.0 - 76};
  double t0 = n ? static_cast<double>(t.t_s.front()) : 0,
         t1 = n ? static_cast<double>(t.t_s.back()) : 3600;
  if (!(t1 > t0)) t1 = t0 + 60;
  const bool pressure = t.pressure_alt_m.size() >= n && !t.pressure_alt_m.empty();
  double lo = alt_lo(s), y1 = alt_hi(s);
  if (pressure) {
    for (std::size_t i = 0; i < n; ++i) {
      lo = std::min(lo, t.pressure_alt_m[i]);
      y1 = std::max(y1, t.pressure_alt_m[i]);
    }
  }
  double y0 = std::max(0.0, lo - 0.05 * (y1 - lo));
  y1 += 0.12 * (y1 - y0);
  nice_range(y0, y1, 5);
  a.x_min = t0, a.x_max = t1, a.y_min = y0, a.y_max = y1;
  AxesStyle st;
  st.x_label = s.utc_offset_min
                   ? "time (UTC; local time = " + model::utc_offset_text(*s.utc_offset_min) + ")"
                   : std::string("time (UTC)");
  st.y_label = "altitude (m)";
  st.x_ticks = 10;
  st.x_format = [](double sec) { return core::clock_text(std::llround(sec), false); };
  // Ticks on whole 10/15/30/60 minutes, not on decimal seconds.
  const double span_min = (t1 - t0) / 60;
  double step_min = 5;
  for (double cand : {5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 180.0, 360.0}) {
    step_min = cand;
    if (span_min / cand <= 10) break;
  }
  for (double x = std::ceil(t0 / (step_min * 60)) * step_min * 60; x <= t1; x += step_min * 60) {
    st.x_tick_values.push_back(x);
  }
  draw_axes(cr, a, st);
  const MarkStyle altitude{{0.12, 0.30, 0.60}, LegendMark::kLine, 1.6};
  const MarkStyle pressure_style{{0.80, 0.35, 0.05}, LegendMark::kLine, 1.2};
  const MarkStyle outlier_style{palette::kAccent, LegendMark::kHollowBox, 5};
  std::vector<LegendItem> airspace_items;
  draw_airspace_bands(cr, a, s, airspace_items);
  std::vector<double> cx(n), cy(n);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = a.px(static_cast<double>(t.t_s[i]));
    cy[i] = a.py(t.alt_m[i]);
  }
  if (n >= 2) {
    ClipTo clip(cr, a.frame);
    cairo_move_to(cr, cx[0], a.py(y0));
    for (std::size_t i = 0; i < n; ++i) cairo_line_to(cr, cx[i], cy[i]);
    cairo_line_to(cr, cx[n - 1], a.py(y0));
    cairo_close_path(cr);
    set_color(cr, {0.55, 0.68, 0.85}, 0.35);
    cairo_fill(cr);
    path_polyline(cr, cx, cy);
    use_line_style(cr, altitude);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    if (pressure) {
      std::vector<double> py(n);
      for (std::size_t i = 0; i < n; ++i) py[i] = a.py(t.pressure_alt_m[i]);
      path_polyline(cr, cx, py);
      use_line_style(cr, pressure_style);
      cairo_stroke(cr);
    }
    // Altitude outliers (src/xc/README.md §Altitude outliers): left out of the line, marked where
    // they were.
    auto mark_outliers = [&](const std::vector<std::int64_t>& at, const std::vector<double>& alt) {
      for (std::int64_t k : at) {
        if (k < 0 || static_cast<std::size_t>(k) >= n) continue;
        const auto i = static_cast<std::size_t>(k);
        draw_marker(cr, cx[i], a.py(alt[i]), outlier_style);
      }
    };
    mark_outliers(t.alt_outliers, t.alt_m);
    if (pressure) mark_outliers(t.pressure_alt_outliers, t.pressure_alt_m);
  }
  // Verticals at the solution's points, by fix index into the scored track.
  const MarkStyle start_time{palette::kGood, LegendMark::kDashed, 1.5};
  const MarkStyle closing_time{palette::kAccent, LegendMark::kDashed, 1.5};
  const MarkStyle turnpoint_time{palette::kBest, LegendMark::kDashed, 1.5};
  const MarkStyle finish_time{palette::kInk, LegendMark::kDashed, 1.5};
  struct Mark {
    const XcPoint* p;
    std::string label;
    const MarkStyle* style;
  };
  std::vector<Mark> marks;
  const auto& b = s.best;
  std::vector<LegendItem> items = {{t.alt_source == model::XcAltitudeSource::kPressure
                                        ? "altitude (pressure)"
                                        : "altitude (GNSS)",
                                    altitude}};
  if (pressure) items.emplace_back("altitude (pressure)", pressure_style);
  items.insert(items.end(), airspace_items.begin(), airspace_items.end());
  if (!t.alt_outliers.empty() || !t.pressure_alt_outliers.empty()) {
    items.emplace_back("altitude outlier, interpolated (" +
                           std::to_string(t.alt_outliers.size() + t.pressure_alt_outliers.size()) +
                           " fixes)",
                       outlier_style);
  }
  if (b.found) {
    if (!b.endpoints.empty()) marks.push_back({&b.endpoints.front(), "start", &start_time});
    if (!b.closing.empty()) marks.push_back({&b.closing.front(), "close", &closing_time});
    for (std::size_t i = 0; i < b.turnpoints.size(); ++i) {
      marks.push_back({&b.turnpoints[i], "TP" + std::to_string(i + 1), &turnpoint_time});
    }
    if (b.closing.size() > 1) marks.push_back({&b.closing.back(), "close", &closing_time});
    if (b.endpoints.size() > 1) marks.push_back({&b.endpoints.back(), "finish", &finish_time});
    if (!b.endpoints.empty()) items.emplace_back("start of scored distance", start_time);
    if (!b.turnpoints.empty()) items.emplace_back("turnpoint", turnpoint_time);
    if (!b.closing.empty()) items.emplace_back("closing point", closing_time);
    if (b.endpoints.size() > 1) items.emplace_back("finish of scored distance", finish_time);
  }
  LabelPlacer labels(cr, a.frame);
  labels.avoid_line(cx, cy, 1.5);
  for (const auto& m : marks) {
    if (m.p->fix < 0 || static_cast<std::size_t>(m.p->fix) >= n) continue;
    const double x = std::round(cx[static_cast<std::size_t>(m.p->fix)]) + 0.5;
    {
      SavedState saved(cr);
      use_line_style(cr, *m.style, 0.9);
      cairo_move_to(cr, x, a.frame.y);
      cairo_line_to(cr, x, a.frame.y + a.frame.h);
      cairo_stroke(cr);
    }
    const double my = a.py(m.p->alt_m);
    draw_marker(cr, x, my, {m.style->color, LegendMark::kDot, 4.5});
    labels.reserve_marker(x, my, 5);
    labels.avoid_segment(x, a.frame.y, x, a.frame.y + a.frame.h, 1);
  }
  for (const auto& m : marks) {
    if (m.p->fix < 0 || static_cast<std::size_t>(m.p->fix) >= n) continue;
    const double x = std::round(cx[static_cast<std::size_t>(m.p->fix)]) + 0.5;
    const std::string tm = time_of_day(m.p->time_utc, false);
    labels.add(m.label + (tm.empty() ? "" : " " + tm), {11.5, true, text_color(m.style->color)}, x,
               a.frame.y + 2, 2, LabelPlacer::kSouth);
  }
  // Maximum altitude.
  if (n > 0) {
    const auto it =
        std::max_element(t.alt_m.begin(), t.alt_m.begin() + static_cast<std::ptrdiff_t>(n));
    const auto i = static_cast<std::size_t>(it - t.alt_m.begin());
    const double x = cx[i], y = cy[i];
    cairo_move_to(cr, x, y - 4);
    cairo_line_to(cr, x - 5, y - 12);
    cairo_line_to(cr, x + 5, y - 12);
    cairo_close_path(cr);
    set_color(cr, palette::kInk);
    cairo_fill(cr);
    labels.reserve({x - 6, y - 13, x + 6, y - 3});
    labels.add("max " + format_fixed(*it, 0) + " m", {11.5, false, palette::kInk}, x, y - 8, 8,
               LabelPlacer::kNorthEast);
  }
  labels.draw();
  const double sx = a.frame.x + a.frame.w + 24;
  const double legend_h = draw_legend(cr, sx, a.frame.y, items);
  const auto& st2 = s.stats;
  double ty = a.frame.y + legend_h + 30;
  const TextStyle fs{12, false, palette::kInk};
  draw_text(cr, sx, ty, "Flight", {14, true, palette::kInk});
  ty += 22;
  for (const std::string& line : {"take-off " + time_of_day(st2.takeoff.time_utc) + " UTC at " +
                                      format_fixed(st2.takeoff.alt_m, 0) + " m",
                                  "landing " + time_of_day(st2.landing.time_utc) + " UTC at " +
                                      format_fixed(st2.landing.alt_m, 0) + " m",
                                  "altitude " + format_fixed(st2.min_alt_m, 0) + " to " +
                                      format_fixed(st2.max_alt_m, 0) + " m",
                                  "duration " + duration_hms(st2.duration_s) + " (h:mm:ss)"}) {
    draw_text(cr, sx, ty, fit_text(cr, line, fs, width_px - sx - 12), fs);
    ty += 19;
  }
}

}  // namespace optiline::render::xc_parts
