#include "render/xc_plate_parts.hpp"

#include <algorithm>
#include <cmath>

#include "model/xc_arithmetic.hpp"

namespace optiline::render::xc_parts {
namespace {

/** The polygon of a solution's scored legs: turnpoints, closed for triangles. */
std::vector<const XcPoint*> leg_points(const XcSolution& sol) {
  std::vector<const XcPoint*> pts;
  const bool closed = sol.closed;
  if (!closed && !sol.endpoints.empty()) pts.push_back(&sol.endpoints.front());
  for (const auto& p : sol.turnpoints) pts.push_back(&p);
  if (!closed && sol.endpoints.size() > 1) pts.push_back(&sol.endpoints.back());
  if (closed && is_triangle(sol) && !sol.turnpoints.empty()) pts.push_back(&sol.turnpoints.front());
  return pts;
}

}  // namespace

/** A leg share meets `threshold_percent` (shares are rounded to 0.01 %, so a share written as
 *  exactly the threshold meets it). */
bool meets_share(double percent, double threshold_percent) {
  return percent + 1e-9 >= threshold_percent;
}

/** Fits the given points (degrees) into `f` with a margin, at most `max_px_per_km` (0: any). */
MapView fit_view(const LocalProjection& proj, const Frame& f, const std::vector<double>& lat,
                 const std::vector<double>& lon, double margin, double max_px_per_km) {
  MapView v;
  v.proj = proj;
  v.frame = f;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t i = 0; i < std::min(lat.size(), lon.size()); ++i) {
    double x = 0, y = 0;
    proj.forward(lat[i], lon[i], x, y);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (x0 > x1) x0 = y0 = -1, x1 = y1 = 1;
  const double w = std::max(x1 - x0, 0.5), h = std::max(y1 - y0, 0.5);
  v.cx_km = 0.5 * (x0 + x1);
  v.cy_km = 0.5 * (y0 + y1);
  v.px_per_km = std::min(f.w * (1 - 2 * margin) / w, f.h * (1 - 2 * margin) / h);
  if (max_px_per_km > 0) v.px_per_km = std::min(v.px_per_km, max_px_per_km);
  return v;
}

double alt_lo(const XcScore& s) {
  double lo = 1e300;
  for (double a : s.track.alt_m) lo = std::min(lo, a);
  return lo > 1e299 ? 0 : lo;
}

double alt_hi(const XcScore& s) {
  double hi = -1e300;
  for (double a : s.track.alt_m) hi = std::max(hi, a);
  return hi < -1e299 ? 1 : hi;
}

/** Track coloured by altitude: consecutive segments of one colour bucket share a path, which
 *  keeps the SVG small for long flights. */
void draw_track(cairo_t* cr, const MapView& v, const XcScore& s, double width, bool by_altitude,
                double alpha) {
  const auto& t = s.track;
  const std::size_t n = std::min(t.lat.size(), t.lon.size());
  if (n < 2) return;
  double a0 = alt_lo(s), a1 = alt_hi(s);
  nice_range(a0, a1, 5);
  SavedState saved(cr);
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  constexpr int kBuckets = 24;
  int current = -1;
  double x = 0, y = 0;
  v.to_px(t.lat[0], t.lon[0], x, y);
  double last_x = x, last_y = y;
  for (std::size_t i = 1; i < n; ++i) {
    v.to_px(t.lat[i], t.lon[i], x, y);
    int bucket = 0;
    if (by_altitude && i < t.alt_m.size()) {
      const double a = 0.5 * (t.alt_m[i - 1] + t.alt_m[i]);
      bucket = std::clamp(static_cast<int>((a - a0) / (a1 - a0) * kBuckets), 0, kBuckets - 1);
    }
    if (bucket != current) {
      if (current >= 0) {
        set_color(cr, by_altitude ? colormap((current + 0.5) / kBuckets) : palette::kTrack, alpha);
        cairo_stroke(cr);
      }
      current = bucket;
      cairo_move_to(cr, last_x, last_y);
    }
    cairo_line_to(cr, x, y);
    last_x = x, last_y = y;
  }
  set_color(cr, by_altitude ? colormap((current + 0.5) / kBuckets) : palette::kTrack, alpha);
  cairo_stroke(cr);
}

bool is_triangle(const XcSolution& sol) { return sol.kind == model::XcFlightKind::kTriangle; }

/** A percentage as a rule writes it: "28%", "15%", "27.5%". */
std::string percent_label(double percent) {
  return format_fixed(percent, std::round(percent) == percent ? 0 : 1) + "%";
}

/** Draws a solution's legs, closing segment, turnpoints and ends; when `labels` is given, the
 *  markers are reserved there and the leg, turnpoint, end and closing labels are queued. With
 *  `share_percent` > 0 each leg is coloured by whether its share of the perimeter meets it. */
void draw_solution(cairo_t* cr, const MapView& v, const XcSolution& sol, const MarkStyle& legs,
                   LabelPlacer* labels, double share_percent) {
  const bool leg_share_colours = share_percent > 0;
  if (!sol.found) return;
  const auto pts = leg_points(sol);
  SavedState saved(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  std::vector<double> lx(pts.size()), ly(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) v.to_px(pts[i]->lat, pts[i]->lon, lx[i], ly[i]);
  auto leg_style = [&](std::size_t i) {
    if (!leg_share_colours || i >= sol.legs.size()) return legs;
    return meets_share(sol.legs[i].percent, share_percent) ? mark::kLegMeetsShare
                                                           : mark::kLegShortOfShare;
  };
  // Legs with a white casing so they read over the track.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      cairo_move_to(cr, lx[i], ly[i]);
      cairo_line_to(cr, lx[i + 1], ly[i + 1]);
      if (pass == 0) {
        set_color(cr, {1, 1, 1}, 0.9);
        cairo_set_line_width(cr, leg_style(i).width + 3);
      } else {
        use_line_style(cr, leg_style(i));
      }
      cairo_stroke(cr);
    }
  }
  double cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0;
  if (sol.closing.size() >= 2) {
    v.to_px(sol.closing[0].lat, sol.closing[0].lon, cx0, cy0);
    v.to_px(sol.closing[1].lat, sol.closing[1].lon, cx1, cy1);
    use_line_style(cr, mark::kClosing);
    cairo_move_to(cr, cx0, cy0);
    cairo_line_to(cr, cx1, cy1);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    draw_marker(cr, cx0, cy0, mark::kClosingPoint);
    draw_marker(cr, cx1, cy1, mark::kClosingPoint);
  }
  std::vector<double> tx(sol.turnpoints.size()), ty(sol.turnpoints.size());
  for (std::size_t i = 0; i < sol.turnpoints.size(); ++i) {
    v.to_px(sol.turnpoints[i].lat, sol.turnpoints[i].lon, tx[i], ty[i]);
    draw_marker(cr, tx[i], ty[i], {legs.color, LegendMark::kDot, mark::kTurnpoint.width});
  }
  std::vector<double> ex(sol.endpoints.size()), ey(sol.endpoints.size());
  for (std::size_t i = 0; i < sol.endpoints.size(); ++i) {
    v.to_px(sol.endpoints[i].lat, sol.endpoints[i].lon, ex[i], ey[i]);
    draw_marker(cr, ex[i], ey[i], i == 0 ? mark::kStart : mark::kFinish);
  }
  if (!labels) return;
  for (std::size_t i = 0; i < tx.size(); ++i) labels->reserve_marker(tx[i], ty[i], 7);
  for (std::size_t i = 0; i < ex.size(); ++i) labels->reserve_marker(ex[i], ey[i], 7);
  if (sol.closing.size() >= 2) {
    labels->reserve_marker(cx0, cy0, 6);
    labels->reserve_marker(cx1, cy1, 6);
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    labels->avoid_segment(lx[i], ly[i], lx[i + 1], ly[i + 1], 3);
  }
  // Turnpoints first (the most important), then the ends, the legs and the closing gap.
  for (std::size_t i = 0; i < tx.size(); ++i) {
    const std::string t = time_of_day(sol.turnpoints[i].time_utc, false);
    labels->add("TP" + std::to_string(i + 1) + (t.empty() ? "" : " " + t),
                {12, true, palette::kInk}, tx[i], ty[i], 9, LabelPlacer::kNorthEast);
  }
  for (std::size_t i = 0; i < ex.size(); ++i) {
    labels->add(i == 0 ? "start" : "finish", {12, true, palette::kInk}, ex[i], ey[i], 9,
                LabelPlacer::kSouthEast);
  }
  for (std::size_t i = 0; i + 1 < pts.size() && i < sol.legs.size(); ++i) {
    std::string text = format_fixed(sol.legs[i].km, 2) + " km";
    // The share once rounded from the exact figure, beside the rule's threshold (the text every
    // output uses: model::leg_share_text), never the 0.01 % figure of the JSON rounded again.
    if (is_triangle(sol)) text += " · " + model::leg_share_text(sol, i);
    labels->add(text, {12, true, text_color(leg_style(i).color)}, 0.5 * (lx[i] + lx[i + 1]),
                0.5 * (ly[i] + ly[i + 1]), 4, LabelPlacer::kNorth);
  }
  if (sol.closing.size() >= 2) {
    labels->add("closing " + format_fixed(sol.closing_km, 2) + " km",
                {11.5, true, palette::kAccentText}, 0.5 * (cx0 + cx1), 0.5 * (cy0 + cy1), 8,
                LabelPlacer::kSouthEast);
  }
}

std::string solution_line(const XcSolution& sol) {
  if (!sol.found) return (sol.name.empty() ? sol.type : sol.name) + ": none";
  return (sol.name.empty() ? sol.type : sol.name) + ": " + model::score_formula(sol) + " pts";
}

std::string pilot_line(const XcScore& s) {
  std::string p = s.pilot.empty() ? "unknown pilot" : s.pilot;
  if (!s.date.empty()) p += ", " + s.date;
  if (!s.glider.empty()) p += ", " + s.glider;
  return p;
}

void frame_border(cairo_t* cr, const Frame& f) {
  set_color(cr, palette::kMuted);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, std::round(f.x) + 0.5, std::round(f.y) + 0.5, std::round(f.w),
                  std::round(f.h));
  cairo_stroke(cr);
}

void panel_fill(cairo_t* cr, const Frame& f) {
  cairo_rectangle(cr, f.x, f.y, f.w, f.h);
  set_color(cr, palette::kPanel);
  cairo_fill(cr);
}

/** Text colour for a mark colour: the accent and the green are darkened to read as text. */
Rgb text_color(Rgb c) {
  if (c.r == palette::kAccent.r && c.g == palette::kAccent.g) return palette::kAccentText;
  if (c.r == palette::kGood.r && c.g == palette::kGood.g) return palette::kGoodText;
  return c;
}

}  // namespace optiline::render::xc_parts
