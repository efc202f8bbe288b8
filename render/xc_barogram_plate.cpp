// The XC barogram plate: altitude against time with the scored points' times, and the ground
// under the track when a terrain was given (src/xc/README.md, "Terrain").
#include "render/xc_plate_parts.hpp"

#include <algorithm>
#include <cmath>

#include "model/xc_local_time.hpp"

namespace optiline::render::xc_parts {
namespace {

/** A vertical at one of the solution's points. */
struct BaroMark {
  const XcPoint* p;
  std::string label;
  MarkStyle style;
};

const MarkStyle kAltitude{{0.12, 0.30, 0.60}, LegendMark::kLine, 1.6};
const MarkStyle kPressure{{0.80, 0.35, 0.05}, LegendMark::kLine, 1.2};
const MarkStyle kOutlier{palette::kAccent, LegendMark::kHollowBox, 5};
const MarkStyle kGround{{0.45, 0.34, 0.20}, LegendMark::kBox, 10};

bool has_pressure(const model::XcTrack& t, std::size_t n) {
  return t.pressure_alt_m.size() >= n && !t.pressure_alt_m.empty();
}

/** The altitude axis's range: the track's altitudes, pressure altitudes and ground heights. */
void altitude_range(const XcScore& s, std::size_t n, double& y0, double& y1) {
  const auto& t = s.track;
  double lo = alt_lo(s);
  y1 = alt_hi(s);
  for (std::size_t i = 0; has_pressure(t, n) && i < n; ++i) {
    lo = std::min(lo, t.pressure_alt_m[i]);
    y1 = std::max(y1, t.pressure_alt_m[i]);
  }
  for (const auto& g : t.ground_m) {
    if (g) lo = std::min(lo, *g);
  }
  y0 = std::max(0.0, lo - 0.05 * (y1 - lo));
  y1 += 0.12 * (y1 - y0);
  nice_range(y0, y1, 5);
}

/** The time axis: UTC with the local offset named, ticks on whole 5 to 360 minutes. */
AxesStyle time_axis_style(const XcScore& s, double t0, double t1) {
  AxesStyle st;
  st.x_label = s.utc_offset_min
                   ? "time (UTC; local time = " + model::utc_offset_text(*s.utc_offset_min) + ")"
                   : std::string("time (UTC)");
  st.y_label = "altitude (m)";
  st.x_ticks = 10;
  st.x_format = [](double sec) { return core::clock_text(std::llround(sec), false); };
  const double span_min = (t1 - t0) / 60;
  double step_min = 5;
  for (double cand : {5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 180.0, 360.0}) {
    step_min = cand;
    if (span_min / cand <= 10) break;
  }
  for (double x = std::ceil(t0 / (step_min * 60)) * step_min * 60; x <= t1; x += step_min * 60) {
    st.x_tick_values.push_back(x);
  }
  return st;
}

/** The plate's header and axes. */
Axes barogram_axes(cairo_t* cr, const XcScore& s, std::size_t n, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Barogram: " + pilot_line(s),
                    "altitude against UTC time; verticals mark the turnpoints and closing points "
                    "of the best solution (" +
                        solution_line(s.best) + ")" +
                        (s.track.ground_m.empty() ? "" : "; brown: the ground under the track"));
  const auto& t = s.track;
  Axes a;
  a.frame = {100, 100, width_px - 400.0, height_px - 100.0 - 76};
  double t0 = n ? static_cast<double>(t.t_s.front()) : 0,
         t1 = n ? static_cast<double>(t.t_s.back()) : 3600;
  if (!(t1 > t0)) t1 = t0 + 60;
  double y0 = 0, y1 = 0;
  altitude_range(s, n, y0, y1);
  a.x_min = t0, a.x_max = t1, a.y_min = y0, a.y_max = y1;
  draw_axes(cr, a, time_axis_style(s, t0, t1));
  return a;
}

/** The ground under the track, filled down to the axis, in runs of fixes with a known ground. */
void draw_ground(cairo_t* cr, const Axes& a, const model::XcTrack& t,
                 const std::vector<double>& cx) {
  const std::size_t n = std::min(cx.size(), t.ground_m.size());
  std::size_t i = 0;
  while (i < n) {
    if (!t.ground_m[i]) {
      ++i;
      continue;
    }
    cairo_move_to(cr, cx[i], a.py(a.y_min));
    for (; i < n && t.ground_m[i]; ++i) cairo_line_to(cr, cx[i], a.py(*t.ground_m[i]));
    cairo_line_to(cr, cx[i - 1], a.py(a.y_min));
    cairo_close_path(cr);
    set_color(cr, kGround.color, 0.55);
    cairo_fill(cr);
  }
}

/** Altitude outliers (src/xc/README.md §Altitude outliers): left out of the line, marked. */
void mark_outliers(cairo_t* cr, const Axes& a, const std::vector<double>& cx,
                   const std::vector<std::int64_t>& at, const std::vector<double>& alt) {
  for (std::int64_t k : at) {
    if (k < 0 || static_cast<std::size_t>(k) >= cx.size()) continue;
    const auto i = static_cast<std::size_t>(k);
    draw_marker(cr, cx[i], a.py(alt[i]), kOutlier);
  }
}

/** The altitude filled down to the axis, the ground over it, then the altitude lines. */
void draw_altitude(cairo_t* cr, const Axes& a, const model::XcTrack& t,
                   const std::vector<double>& cx, const std::vector<double>& cy) {
  const std::size_t n = cx.size();
  if (n < 2) return;
  ClipTo clip(cr, a.frame);
  cairo_move_to(cr, cx[0], a.py(a.y_min));
  for (std::size_t i = 0; i < n; ++i) cairo_line_to(cr, cx[i], cy[i]);
  cairo_line_to(cr, cx[n - 1], a.py(a.y_min));
  cairo_close_path(cr);
  set_color(cr, {0.55, 0.68, 0.85}, 0.35);
  cairo_fill(cr);
  draw_ground(cr, a, t, cx);
  path_polyline(cr, cx, cy);
  use_line_style(cr, kAltitude);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
  const bool pressure = has_pressure(t, n);
  if (pressure) {
    std::vector<double> py(n);
    for (std::size_t i = 0; i < n; ++i) py[i] = a.py(t.pressure_alt_m[i]);
    path_polyline(cr, cx, py);
    use_line_style(cr, kPressure);
    cairo_stroke(cr);
  }
  mark_outliers(cr, a, cx, t.alt_outliers, t.alt_m);
  if (pressure) mark_outliers(cr, a, cx, t.pressure_alt_outliers, t.pressure_alt_m);
}

/** The legend's track entries: altitude, pressure altitude, ground, airspaces, outliers. */
std::vector<LegendItem> track_legend(const model::XcTrack& t, std::size_t n,
                                     const std::vector<LegendItem>& airspace_items) {
  std::vector<LegendItem> items = {{t.alt_source == model::XcAltitudeSource::kPressure
                                        ? "altitude (pressure)"
                                        : "altitude (GNSS)",
                                    kAltitude}};
  if (has_pressure(t, n)) items.emplace_back("altitude (pressure)", kPressure);
  if (!t.ground_m.empty()) items.emplace_back("ground (terrain)", kGround);
  items.insert(items.end(), airspace_items.begin(), airspace_items.end());
  if (!t.alt_outliers.empty() || !t.pressure_alt_outliers.empty()) {
    items.emplace_back("altitude outlier, interpolated (" +
                           std::to_string(t.alt_outliers.size() + t.pressure_alt_outliers.size()) +
                           " fixes)",
                       kOutlier);
  }
  return items;
}

/** The best solution's points as verticals, with their legend entries added to `items`. */
std::vector<BaroMark> solution_marks(const XcSolution& b, std::vector<LegendItem>& items) {
  const MarkStyle start{palette::kGood, LegendMark::kDashed, 1.5};
  const MarkStyle closing{palette::kAccent, LegendMark::kDashed, 1.5};
  const MarkStyle turnpoint{palette::kBest, LegendMark::kDashed, 1.5};
  const MarkStyle finish{palette::kInk, LegendMark::kDashed, 1.5};
  std::vector<BaroMark> marks;
  if (!b.found) return marks;
  if (!b.endpoints.empty()) marks.push_back({&b.endpoints.front(), "start", start});
  if (!b.closing.empty()) marks.push_back({&b.closing.front(), "close", closing});
  for (std::size_t i = 0; i < b.turnpoints.size(); ++i) {
    marks.push_back({&b.turnpoints[i], "TP" + std::to_string(i + 1), turnpoint});
  }
  if (b.closing.size() > 1) marks.push_back({&b.closing.back(), "close", closing});
  if (b.endpoints.size() > 1) marks.push_back({&b.endpoints.back(), "finish", finish});
  if (!b.endpoints.empty()) items.emplace_back("start of scored distance", start);
  if (!b.turnpoints.empty()) items.emplace_back("turnpoint", turnpoint);
  if (!b.closing.empty()) items.emplace_back("closing point", closing);
  if (b.endpoints.size() > 1) items.emplace_back("finish of scored distance", finish);
  return marks;
}

/** The verticals at the marks (by fix index into the scored track) and their labels. */
void draw_marks(cairo_t* cr, const Axes& a, const std::vector<BaroMark>& marks,
                const std::vector<double>& cx, LabelPlacer& labels) {
  const auto x_of = [&](const BaroMark& m) {
    return std::round(cx[static_cast<std::size_t>(m.p->fix)]) + 0.5;
  };
  const auto on_track = [&](const BaroMark& m) {
    return m.p->fix >= 0 && static_cast<std::size_t>(m.p->fix) < cx.size();
  };
  for (const auto& m : marks) {
    if (!on_track(m)) continue;
    const double x = x_of(m);
    {
      SavedState saved(cr);
      use_line_style(cr, m.style, 0.9);
      cairo_move_to(cr, x, a.frame.y);
      cairo_line_to(cr, x, a.frame.y + a.frame.h);
      cairo_stroke(cr);
    }
    const double my = a.py(m.p->alt_m);
    draw_marker(cr, x, my, {m.style.color, LegendMark::kDot, 4.5});
    labels.reserve_marker(x, my, 5);
    labels.avoid_segment(x, a.frame.y, x, a.frame.y + a.frame.h, 1);
  }
  for (const auto& m : marks) {
    if (!on_track(m)) continue;
    const std::string tm = time_of_day(m.p->time_utc, false);
    labels.add(m.label + (tm.empty() ? "" : " " + tm), {11.5, true, text_color(m.style.color)},
               x_of(m), a.frame.y + 2, 2, LabelPlacer::kSouth);
  }
}

/** A triangle and a label at the maximum altitude. */
void draw_max_altitude(cairo_t* cr, const model::XcTrack& t, const std::vector<double>& cx,
                       const std::vector<double>& cy, LabelPlacer& labels) {
  if (cx.empty()) return;
  const auto end = t.alt_m.begin() + static_cast<std::ptrdiff_t>(cx.size());
  const auto it = std::max_element(t.alt_m.begin(), end);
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

/** "take-off 12 m above the ground (1510 m)" or why it is unknown. */
std::string ground_line(const char* what, const model::XcGroundAt& g) {
  if (!g.ground_m || !g.above_ground_m) return std::string(what) + ": ground unknown";
  return std::string(what) + " " + format_fixed(std::abs(*g.above_ground_m), 0) + " m " +
         (*g.above_ground_m < 0 ? "below" : "above") + " ground (" + format_fixed(*g.ground_m, 0) +
         " m)";
}

/** The flight's facts beside the legend, with the ground check's. */
void draw_flight_panel(cairo_t* cr, const XcScore& s, double sx, double ty, int width_px) {
  const auto& st = s.stats;
  std::vector<std::string> lines = {
      "take-off " + time_of_day(st.takeoff.time_utc) + " UTC at " +
          format_fixed(st.takeoff.alt_m, 0) + " m",
      "landing " + time_of_day(st.landing.time_utc) + " UTC at " +
          format_fixed(st.landing.alt_m, 0) + " m",
      "altitude " + format_fixed(st.min_alt_m, 0) + " to " + format_fixed(st.max_alt_m, 0) + " m",
      "duration " + duration_hms(st.duration_s) + " (h:mm:ss)"};
  if (s.terrain && !s.terrain->files.empty()) {
    lines.push_back(ground_line("take-off", s.terrain->takeoff));
    lines.push_back(ground_line("landing", s.terrain->landing));
    if (s.terrain->min_above_ground_m) {
      lines.push_back("lowest height above ground " +
                      format_fixed(*s.terrain->min_above_ground_m, 0) + " m");
    }
  } else if (s.terrain) {
    lines.emplace_back("no terrain: no ground, no height above it");
  }
  const TextStyle fs{12, false, palette::kInk};
  draw_text(cr, sx, ty, "Flight", {14, true, palette::kInk});
  ty += 22;
  for (const std::string& line : lines) {
    draw_text(cr, sx, ty, fit_text(cr, line, fs, width_px - sx - 12), fs);
    ty += 19;
  }
}

}  // namespace

/** Altitude against time with the turnpoint times and the ground under the track. */
void draw_xc_barogram(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  const auto& t = s.track;
  const std::size_t n = std::min(t.alt_m.size(), t.t_s.size());
  const Axes a = barogram_axes(cr, s, n, width_px, height_px);
  std::vector<LegendItem> airspace_items;
  draw_airspace_bands(cr, a, s, airspace_items);
  std::vector<double> cx(n), cy(n);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = a.px(static_cast<double>(t.t_s[i]));
    cy[i] = a.py(t.alt_m[i]);
  }
  draw_altitude(cr, a, t, cx, cy);
  std::vector<LegendItem> items = track_legend(t, n, airspace_items);
  const std::vector<BaroMark> marks = solution_marks(s.best, items);
  LabelPlacer labels(cr, a.frame);
  labels.avoid_line(cx, cy, 1.5);
  draw_marks(cr, a, marks, cx, labels);
  draw_max_altitude(cr, t, cx, cy, labels);
  labels.draw();
  const double sx = a.frame.x + a.frame.w + 24;
  const double legend_h = draw_legend(cr, sx, a.frame.y, items);
  draw_flight_panel(cr, s, sx, a.frame.y + legend_h + 30, width_px);
}

}  // namespace optiline::render::xc_parts
