#include "render/xc_plates.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/local_projection.hpp"
#include "model/xc_arithmetic.hpp"
#include "model/xc_local_time.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/gl/track_scene.hpp"

namespace optiline::render {
namespace {

using model::XcPoint;
using model::XcScore;
using model::XcSolution;

using core::LocalProjection;

/** Map plate canvas, px. */
constexpr int kXcMapW = 1400, kXcMapH = 900;
/** Tree and search plate canvas, px. */
constexpr int kXcTreeW = 1400, kXcTreeH = 900;
/** Triangles plate canvas, px. */
constexpr int kXcTrianglesW = 1400, kXcTrianglesH = 780;
/** Barogram plate canvas, px. */
constexpr int kXcBarogramW = 1400, kXcBarogramH = 600;

/** Equal-aspect placement of projected kilometres in a frame. */
struct MapView {
  LocalProjection proj{0, 0};
  Frame frame;
  double cx_km = 0, cy_km = 0;  // km at the frame centre
  double px_per_km = 1;
  void to_px(double lat, double lon, double& x, double& y) const {
    double xk = 0, yk = 0;
    proj.forward(lat, lon, xk, yk);
    x = frame.x + frame.w / 2 + (xk - cx_km) * px_per_km;
    y = frame.y + frame.h / 2 - (yk - cy_km) * px_per_km;
  }
};

/** Fits the given points (degrees) into `f` with a margin, at most `max_px_per_km` (0: any). */
MapView fit_view(const LocalProjection& proj, const Frame& f, const std::vector<double>& lat,
                 const std::vector<double>& lon, double margin, double max_px_per_km = 0) {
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

/** "12.5° E" for a longitude in any turn (a track across the antimeridian has ticks past 180). */
std::string lon_text(double lon, int decimals) {
  const double l = std::remainder(lon, 360.0);
  if (std::abs(std::abs(l) - 180) < 1e-9) return format_fixed(180, decimals) + "°";
  return format_fixed(std::abs(l), decimals) + (l >= 0 ? "° E" : "° W");
}

/** Graticule lines at a nice degree step with labels on the frame edges (reserved in `labels`). */
void draw_graticule(cairo_t* cr, const MapView& v, const XcScore& s, LabelPlacer& labels) {
  const auto& t = s.track;
  if (t.lat.empty()) return;
  // Degree range of the frame: widen the track's range until it covers the frame.
  const double km_w = v.frame.w / v.px_per_km, km_h = v.frame.h / v.px_per_km;
  const double lat_c = v.proj.lat0_deg() + v.cy_km / 111.195;
  const double coslat = std::max(0.05, std::cos(lat_c * M_PI / 180));
  const double lon_c = v.proj.lon0_deg() + v.cx_km / (111.195 * coslat);
  const double dlat = km_h / 111.195 * 0.6, dlon = km_w / (111.195 * coslat) * 0.6;
  const auto lat_ticks = nice_ticks(lat_c - dlat, lat_c + dlat, 5);
  const auto lon_ticks = nice_ticks(lon_c - dlon, lon_c + dlon, 6);
  const int ld = std::max(tick_decimals(lat_ticks), 1), od = std::max(tick_decimals(lon_ticks), 1);
  {
    ClipTo clip(cr, v.frame);
    set_color(cr, {0.80, 0.83, 0.87});
    cairo_set_line_width(cr, 0.8);
    for (double la : lat_ticks) {
      for (int k = 0; k <= 40; ++k) {
        double x = 0, y = 0;
        v.to_px(la, lon_c - dlon + 2 * dlon * k / 40, x, y);
        if (k == 0)
          cairo_move_to(cr, x, y);
        else
          cairo_line_to(cr, x, y);
      }
    }
    for (double lo : lon_ticks) {
      for (int k = 0; k <= 40; ++k) {
        double x = 0, y = 0;
        v.to_px(lat_c - dlat + 2 * dlat * k / 40, lo, x, y);
        if (k == 0)
          cairo_move_to(cr, x, y);
        else
          cairo_line_to(cr, x, y);
      }
    }
    cairo_stroke(cr);
  }
  const TextStyle st{11, false, palette::kMuted};
  for (double la : lat_ticks) {
    double x = 0, y = 0;
    v.to_px(la, lon_c, x, y);
    (void)x;
    // Above the scale-bar box in the lower left.
    if (y > v.frame.y + 10 && y < v.frame.y + v.frame.h - 72) {
      labels.reserve(box_of(draw_label(cr, v.frame.x + 4, y,
                                       format_fixed(std::abs(la), ld) + (la >= 0 ? "° N" : "° S"),
                                       st, HAlign::kLeft, VAlign::kMiddle)));
    }
  }
  for (double lo : lon_ticks) {
    double x = 0, y = 0;
    v.to_px(lat_c, lo, x, y);
    if (x > v.frame.x + 30 && x < v.frame.x + v.frame.w - 80) {
      labels.reserve(box_of(draw_label(cr, x, v.frame.y + 12, lon_text(lo, od), st, HAlign::kCenter,
                                       VAlign::kMiddle)));
    }
  }
}

void draw_north_arrow(cairo_t* cr, double x, double y) {
  cairo_move_to(cr, x, y - 24);
  cairo_line_to(cr, x + 9, y + 8);
  cairo_line_to(cr, x, y + 2);
  cairo_close_path(cr);
  set_color(cr, palette::kInk);
  cairo_fill(cr);
  cairo_move_to(cr, x, y - 24);
  cairo_line_to(cr, x - 9, y + 8);
  cairo_line_to(cr, x, y + 2);
  cairo_close_path(cr);
  set_color(cr, {1, 1, 1});
  cairo_fill_preserve(cr);
  set_color(cr, palette::kInk);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
  draw_text(cr, x, y - 30, "N", {14, true, palette::kInk}, HAlign::kCenter, VAlign::kBaseline);
}

bool is_triangle(const XcSolution& sol) { return sol.kind == model::XcFlightKind::kTriangle; }

/** A leg share meets `threshold_percent` (shares are rounded to 0.01 %, so a share written as
 *  exactly the threshold meets it). */
bool meets_share(double percent, double threshold_percent) {
  return percent + 1e-9 >= threshold_percent;
}

/** A percentage as a rule writes it: "28%", "15%", "27.5%". */
std::string percent_label(double percent) {
  return format_fixed(percent, std::round(percent) == percent ? 0 : 1) + "%";
}

/** The projection's name and centre, for the map's corner. */
std::string projection_label(const LocalProjection& p) {
  const double la = p.lat0_deg(), lo = p.lon0_deg();
  return "azimuthal equidistant, centre " + format_fixed(std::abs(la), 3) +
         (la >= 0 ? "° N " : "° S ") + format_fixed(std::abs(lo), 3) + (lo >= 0 ? "° E" : "° W") +
         ", sphere R " + format_fixed(core::kFaiSphereRadiusKm, 0) + " km";
}

/** The polygon of a solution's scored legs: turnpoints, closed for triangles. */
std::vector<const XcPoint*> leg_points(const XcSolution& sol) {
  std::vector<const XcPoint*> pts;
  const bool closed = sol.closed || !sol.closing.empty();
  if (!closed && !sol.endpoints.empty()) pts.push_back(&sol.endpoints.front());
  for (const auto& p : sol.turnpoints) pts.push_back(&p);
  if (!closed && sol.endpoints.size() > 1) pts.push_back(&sol.endpoints.back());
  if (closed && is_triangle(sol) && !sol.turnpoints.empty()) pts.push_back(&sol.turnpoints.front());
  return pts;
}

/** A scored leg: every leg of every plate is one width, its colour says what it shows. */
MarkStyle leg_mark(Rgb color) { return {color, LegendMark::kLine, 3}; }

/** A fix the score uses (turnpoint, start, finish): one dot size on every plate. */
MarkStyle fix_mark(Rgb color) { return {color, LegendMark::kDot, 6}; }

/** The marks of the XC plates: each is drawn and listed in its legend from the same object. */
namespace mark {
const MarkStyle kLegs = leg_mark(palette::kBest);
const MarkStyle kLegMeetsShare = leg_mark(palette::kGood);
const MarkStyle kLegShortOfShare = leg_mark(palette::kAccent);
const MarkStyle kClosing{palette::kAccent, LegendMark::kDashed, 2.5};
const MarkStyle kTurnpoint = fix_mark(palette::kBest);
const MarkStyle kStart = fix_mark(palette::kGood);
const MarkStyle kFinish = fix_mark(palette::kInk);
const MarkStyle kClosingPoint{palette::kAccent, LegendMark::kSquare, 5};
const MarkStyle kTakeoff{palette::kGood, LegendMark::kTriangleUp, 7};
const MarkStyle kLanding{palette::kInk, LegendMark::kTriangleDown, 7};
const MarkStyle kTrackGrey{palette::kTrack, LegendMark::kLine, 1.2};
const MarkStyle kClaim{palette::kReference, LegendMark::kDashed, 2};
const MarkStyle kClaimPoint{palette::kReference, LegendMark::kHollowBox, 6};
}  // namespace mark

/** "HH:MM" of an ISO time, or "" when it has none. */
std::string hh_mm(const std::string& iso) {
  return iso.size() >= 16 ? iso.substr(11, 5) : std::string();
}

/** Text colour for a mark colour: the accent and the green are darkened to read as text. */
Rgb text_color(Rgb c) {
  if (c.r == palette::kAccent.r && c.g == palette::kAccent.g) return palette::kAccentText;
  if (c.r == palette::kGood.r && c.g == palette::kGood.g) return palette::kGoodText;
  return c;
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
    const std::string t = hh_mm(sol.turnpoints[i].time_utc);
    labels->add("TP" + std::to_string(i + 1) + (t.empty() ? "" : " " + t),
                {12, true, palette::kInk}, tx[i], ty[i], 9, LabelPlacer::kNorthEast);
  }
  for (std::size_t i = 0; i < ex.size(); ++i) {
    labels->add(i == 0 ? "start" : "finish", {12, true, palette::kInk}, ex[i], ey[i], 9,
                LabelPlacer::kSouthEast);
  }
  for (std::size_t i = 0; i + 1 < pts.size() && i < sol.legs.size(); ++i) {
    std::string text = format_fixed(sol.legs[i].km, 2) + " km";
    if (is_triangle(sol)) text += " · " + format_fixed(sol.legs[i].percent, 1) + "%";
    labels->add(text, {12, true, text_color(leg_style(i).color)}, 0.5 * (lx[i] + lx[i + 1]),
                0.5 * (ly[i] + ly[i + 1]), 4, LabelPlacer::kNorth);
  }
  if (sol.closing.size() >= 2) {
    labels->add("closing " + format_fixed(sol.closing_km, 2) + " km",
                {11.5, true, palette::kAccentText}, 0.5 * (cx0 + cx1), 0.5 * (cy0 + cy1), 8,
                LabelPlacer::kSouthEast);
  }
}

/** Legend entries for what draw_solution drew of `sol` (only what is on the plate). */
std::vector<LegendItem> solution_legend(const XcSolution& sol, double share_percent) {
  std::vector<LegendItem> items;
  if (!sol.found) return items;
  if (share_percent > 0) {
    items.emplace_back("leg ≥ " + percent_label(share_percent) + " of the perimeter",
                       mark::kLegMeetsShare);
    items.emplace_back("leg < " + percent_label(share_percent) + " of the perimeter",
                       mark::kLegShortOfShare);
  } else {
    items.emplace_back("scored legs", mark::kLegs);
  }
  if (!sol.turnpoints.empty()) items.emplace_back("turnpoint", mark::kTurnpoint);
  if (sol.closing.size() >= 2) {
    items.emplace_back("closing segment", mark::kClosing);
    items.emplace_back("closing points", mark::kClosingPoint);
  }
  if (!sol.endpoints.empty()) items.emplace_back("start of scored distance", mark::kStart);
  if (sol.endpoints.size() > 1) items.emplace_back("finish of scored distance", mark::kFinish);
  return items;
}

/** The track as canvas points, for the label placer to keep off. */
void avoid_track(LabelPlacer& labels, const MapView& v, const XcScore& s) {
  const std::size_t n = std::min(s.track.lat.size(), s.track.lon.size());
  std::vector<double> xs(n), ys(n);
  for (std::size_t i = 0; i < n; ++i) v.to_px(s.track.lat[i], s.track.lon[i], xs[i], ys[i]);
  labels.avoid_line(xs, ys, 1.5);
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

/** "claim 189.65, computed 189.65: valid" for the legend. */
std::string claim_line(const model::XcClaim& c) {
  return "claim " + format_fixed(c.claimed_score, 2) + ", computed " +
         format_fixed(c.computed_score, 2) + ": " + (c.valid ? "valid" : "not valid");
}

/** The claim's points as claimed, joined in flight order (dashed), each labelled by role. */
void draw_claim(cairo_t* cr, const MapView& v, const model::XcClaim& c, LabelPlacer& labels) {
  std::vector<double> xs, ys;
  for (const auto& p : c.points) {
    double x = 0, y = 0;
    v.to_px(p.lat, p.lon, x, y);
    xs.push_back(x);
    ys.push_back(y);
  }
  if (xs.size() >= 2) {
    SavedState saved(cr);
    path_polyline(cr, xs, ys);
    use_line_style(cr, mark::kClaim);
    cairo_stroke(cr);
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    draw_marker(cr, xs[i], ys[i], mark::kClaimPoint);
    labels.reserve_marker(xs[i], ys[i], 6);
    labels.add("claim " + c.points[i].role, {11, false, text_color(palette::kReference)}, xs[i],
               ys[i], 8, LabelPlacer::kNorthEast);
  }
}

/** Track on a local map projection with the best solution, scale bar and north arrow. */
void draw_xc_map(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Track and best solution: " + pilot_line(s),
                    solution_line(s.best) + " · rules " + s.rules.name + " " + s.rules.version +
                        " (" + s.rules.earth_model + ") · status " + model::json_name(s.status));
  // The side panel is wide enough for the longest solution line ("Closed FAI Triangle: ...").
  const Frame f{24, 80, width_px - 24.0 - 370, height_px - 80.0 - 24};
  const auto proj = LocalProjection::centred_on(s.track.lat, s.track.lon);
  const MapView v = fit_view(proj, f, s.track.lat, s.track.lon, 0.05);
  panel_fill(cr, f);
  LabelPlacer labels(cr, f);
  // The fixed furniture first, so labels keep off it: north arrow, scale bar, projection name.
  labels.reserve({f.x + f.w - 52, f.y + 12, f.x + f.w - 20, f.y + 64});
  labels.reserve({f.x + 10, f.y + f.h - 64, f.x + 260, f.y + f.h - 12});
  draw_graticule(cr, v, s, labels);
  const bool has_track = !s.track.lat.empty();
  double to_x = 0, to_y = 0, la_x = 0, la_y = 0;
  {
    ClipTo clip(cr, f);
    draw_track(cr, v, s, 1.8, true, 0.95);
    draw_solution(cr, v, s.best, mark::kLegs, &labels, 0);
    if (s.claim) draw_claim(cr, v, *s.claim, labels);
    if (has_track) {
      v.to_px(s.stats.takeoff.lat, s.stats.takeoff.lon, to_x, to_y);
      v.to_px(s.stats.landing.lat, s.stats.landing.lon, la_x, la_y);
      draw_marker(cr, to_x, to_y, mark::kTakeoff);
      draw_marker(cr, la_x, la_y, mark::kLanding);
    }
  }
  if (has_track) {
    labels.reserve_marker(to_x, to_y, 9);
    labels.reserve_marker(la_x, la_y, 9);
    avoid_track(labels, v, s);
  }
  frame_border(cr, f);
  draw_north_arrow(cr, f.x + f.w - 36, f.y + 52);
  cairo_rectangle(cr, f.x + 10, f.y + f.h - 64, 250, 52);
  set_color(cr, {1, 1, 1}, 0.85);
  cairo_fill(cr);
  draw_scale_bar(cr, f.x + 24, f.y + f.h - 40, v.px_per_km, 200, "km");
  draw_text(cr, f.x + 18, f.y + f.h - 20, projection_label(proj), {10.5, false, palette::kMuted});
  labels.draw();
  // Side panel: altitude scale, legend, solution facts.
  const double sx = width_px - 330.0;
  double a0 = alt_lo(s), a1 = alt_hi(s);
  nice_range(a0, a1, 5);
  draw_colorbar(cr, {sx + 8, 110, 18, 200}, a0, a1, "track altitude (m)");
  std::vector<LegendItem> items = {
      {"track (colour: altitude)", palette::kTrack, LegendMark::kGradient, 3}};
  for (auto& it : solution_legend(s.best, 0)) items.push_back(std::move(it));
  if (has_track) {
    items.emplace_back("take-off", mark::kTakeoff);
    items.emplace_back("landing", mark::kLanding);
  }
  if (s.claim) items.emplace_back(claim_line(*s.claim), mark::kClaim);
  double y = 350 + draw_legend(cr, sx, 340, items) + 26;
  draw_text(cr, sx, y, "All flight types", {14, true, palette::kInk});
  y += 22;
  for (const auto& sol : s.solutions) {
    const bool best = sol.found && sol.type == s.best.type;
    const TextStyle st{11.5, best, best ? palette::kBest : palette::kInk};
    draw_text(cr, sx, y, fit_text(cr, solution_line(sol), st, width_px - sx - 12), st);
    y += 19;
  }
  y += 12;
  draw_text(cr, sx, y,
            "track " + format_fixed(s.stats.track_length_km, 1) + " km, " +
                std::to_string(s.stats.fixes) + " fixes",
            {11.5, false, palette::kMuted});
  draw_text(cr, sx, y + 18, "max altitude " + format_fixed(s.stats.max_alt_m, 0) + " m",
            {11.5, false, palette::kMuted});
}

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

/** Tree panel: up to four levels of the rectangle tree, spread over the recorded depth. */
void draw_tree_levels_panel(cairo_t* cr, const XcScore& s, const MapView& v) {
  const Frame& f = v.frame;
  const auto& trace = s.search;
  panel_fill(cr, f);
  std::vector<LegendItem> items;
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
        cairo_stroke(cr);
        items.emplace_back(
            "level " + std::to_string(levels[li]) + ": " + std::to_string(boxes.size()) + " boxes",
            m);
      }
    }
  }
  frame_border(cr, f);
  draw_label(cr, f.x + 12, f.y + 18, "Rectangle tree (each box bounds a run of fixes)",
             {13, true, palette::kInk}, HAlign::kLeft, VAlign::kMiddle);
  draw_legend_row(cr, f.x + 4, f.y + f.h + 20, items);
  cairo_rectangle(cr, f.x + 6, f.y + f.h - 40, 200, 34);
  set_color(cr, {1, 1, 1}, 0.85);
  cairo_fill(cr);
  draw_scale_bar(cr, f.x + 16, f.y + f.h - 14, v.px_per_km, 160, "km");
}

/** Search panel: the boxes of the sampled B&B nodes, pruned under expanded, solutions on top. */
void draw_search_boxes_panel(cairo_t* cr, const XcScore& s, const MapView& v) {
  const Frame& f = v.frame;
  const MarkStyle expanded{palette::kReference, LegendMark::kHollowBox, 1.0};
  const MarkStyle pruned{palette::kAccent, LegendMark::kHollowBox, 1.0};
  const MarkStyle solution{palette::kBest, LegendMark::kHollowBox, 1.8};
  panel_fill(cr, f);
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
        cairo_stroke(cr);
      }
    }
    draw_solution(cr, v, s.best, mark::kLegs, nullptr, 0);
  }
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
  const MapView lv = fit_view(proj, left, s.track.lat, s.track.lon, 0.04);
  MapView rv = lv;
  rv.frame = right;
  draw_tree_levels_panel(cr, s, lv);
  draw_search_boxes_panel(cr, s, rv);
  draw_bound_history_panel(cr, s, {100, 690, width_px - 140.0, height_px - 690.0 - 60});
}

/** Best flat and FAI triangles side by side with leg shares against the rule set's strictest
 *  shortest-leg share (the FAI condition). */
void draw_xc_triangles(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  // The reference share is the rule set's strictest shortest-leg condition (the FAI triangle's
  // 28% in every built-in set); both panels are measured against it.
  const double share = strictest_min_leg_percent(s);
  const std::string share_text = percent_label(share);
  draw_plate_header(cr, width_px, height_px, "Scored triangles: " + pilot_line(s),
                    share > 0 ? "best flat and FAI triangles at the same scale; an FAI triangle "
                                "needs its shortest leg to be at least " +
                                    share_text + " of the perimeter"
                              : "best triangles at the same scale; no triangle type of these "
                                "rules sets a shortest-leg share");
  const XcSolution* tris[2] = {best_triangle(s, false), best_triangle(s, true)};
  const char* names[2] = {"Flat triangle", "FAI triangle"};
  const double gap = 30;
  const double pw = (width_px - 48.0 - gap) / 2;
  const auto proj = LocalProjection::centred_on(s.track.lat, s.track.lon);
  // One scale for both panels, so the two triangles compare by eye.
  double scale = 0;
  std::vector<MapView> views(2);
  for (int i = 0; i < 2; ++i) {
    const Frame f{24 + i * (pw + gap), 84, pw, 500};
    std::vector<double> la, lo;
    if (tris[i]) {
      for (const auto& p : tris[i]->turnpoints) la.push_back(p.lat), lo.push_back(p.lon);
      for (const auto& p : tris[i]->closing) la.push_back(p.lat), lo.push_back(p.lon);
    }
    if (la.empty()) la = s.track.lat, lo = s.track.lon;
    views[i] = fit_view(proj, f, la, lo, 0.12);
    scale = scale == 0 ? views[i].px_per_km : std::min(scale, views[i].px_per_km);
  }
  for (int i = 0; i < 2; ++i) {
    MapView& v = views[i];
    v.px_per_km = scale;
    const Frame& f = v.frame;
    panel_fill(cr, f);
    LabelPlacer labels(cr, f);
    // The panel's own text (name, figures) and the scale bar keep the labels off.
    labels.reserve({f.x, f.y, f.x + f.w, f.y + 50});
    labels.reserve({f.x + 4, f.y + f.h - 34, f.x + 190, f.y + f.h});
    {
      ClipTo clip(cr, f);
      draw_track(cr, v, s, 1.1, false, 0.45);
      if (tris[i]) draw_solution(cr, v, *tris[i], mark::kLegs, &labels, share);
    }
    frame_border(cr, f);
    draw_scale_bar(cr, f.x + 14, f.y + f.h - 14, scale, 160, "km");
    labels.draw();
    const XcSolution* t = tris[i];
    draw_text(cr, f.x + 10, f.y + 22, t ? (t->name.empty() ? names[i] : t->name) : names[i],
              {15, true, palette::kInk});
    if (!t) {
      draw_label(cr, f.x + f.w / 2, f.y + f.h / 2,
                 std::string("no valid ") + (i == 0 ? "flat" : "FAI") + " triangle in this flight",
                 {15, true, palette::kMuted}, HAlign::kCenter, VAlign::kMiddle);
      continue;
    }
    const bool proven = t->status == model::XcStatus::kOptimal;
    const TextStyle facts{12, false, proven ? palette::kInk : palette::kAccentText};
    draw_text(
        cr, f.x + 10, f.y + 42,
        fit_text(
            cr,
            model::score_formula(*t) + " points; closing gap " + format_fixed(t->closing_km, 2) +
                " km (limit " + format_fixed(t->closing_limit_km, 2) + " km)" +
                // "dominated": the search proved only that this type cannot beat the
                // best.
                (proven ? std::string() : " · " + model::json_name(t->status) + ", not proven"),
            facts, f.w - 20),
        facts);
    // Leg shares as bars against the rule's share line.
    const double bx = f.x + 120, bw = f.w - 170, by = f.y + f.h + 28;
    double min_pct = 100;
    for (const auto& l : t->legs) min_pct = std::min(min_pct, l.percent);
    const double pct_max = 50;
    for (std::size_t k = 0; k < t->legs.size() && k < 3; ++k) {
      const double y = by + 30 * static_cast<double>(k);
      const auto& leg = t->legs[k];
      const bool ok = meets_share(leg.percent, share);
      draw_text(cr, f.x + 10, y + 10,
                "leg " + std::to_string(k + 1) + ": " + format_fixed(leg.km, 2) + " km",
                {12, false, palette::kInk}, HAlign::kLeft, VAlign::kMiddle);
      cairo_rectangle(cr, bx, y + 2, bw, 16);
      set_color(cr, palette::kPanel);
      cairo_fill(cr);
      cairo_rectangle(cr, bx, y + 2, bw * std::clamp(leg.percent / pct_max, 0.0, 1.0), 16);
      set_color(cr, ok ? palette::kGood : palette::kAccent, 0.85);
      cairo_fill(cr);
      draw_text(cr, bx + bw * std::clamp(leg.percent / pct_max, 0.0, 1.0) + 6, y + 10,
                format_fixed(leg.percent, 1) + "%", {12, true, palette::kInk}, HAlign::kLeft,
                VAlign::kMiddle);
    }
    if (share <= 0) continue;
    const double x28 = bx + bw * share / pct_max;
    {
      SavedState saved(cr);
      use_line_style(cr, {palette::kInk, LegendMark::kDashed, 1.5});
      cairo_move_to(cr, x28, by - 6);
      cairo_line_to(cr, x28, by + 92);
      cairo_stroke(cr);
    }
    draw_text(cr, x28, by - 10, share_text, {11.5, true, palette::kInk}, HAlign::kCenter,
              VAlign::kBaseline);
    const bool fai_ok = meets_share(min_pct, share);
    draw_text(cr, f.x + 10, by + 112,
              "shortest leg " + format_fixed(min_pct, 1) + "% " +
                  (fai_ok ? "≥ " + share_text + ": meets" : "< " + share_text + ": fails") +
                  " the FAI condition",
              {13, true, fai_ok ? palette::kGoodText : palette::kAccentText}, HAlign::kLeft,
              VAlign::kMiddle);
  }
}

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
  st.x_format = [](double sec) {
    const long long v = std::llround(sec);
    const long long h = (v / 3600) % 24, m = (v / 60) % 60;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%02lld:%02lld", h, m);
    return std::string(buf);
  };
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
    // Altitude outliers (XC.md section 8): left out of the line, marked where they were.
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
    const std::string tm = hh_mm(m.p->time_utc);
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

}  // namespace

double strictest_min_leg_percent(const XcScore& s) {
  double strictest = 0;
  for (const auto& sol : s.solutions) {
    if (is_triangle(sol)) strictest = std::max(strictest, sol.min_leg_percent);
  }
  return strictest;
}

const XcSolution* best_triangle(const XcScore& s, bool strict) {
  const double strictest = strictest_min_leg_percent(s);
  const XcSolution* best = nullptr;
  for (const auto& sol : s.solutions) {
    const bool is_strict = strictest > 0 && sol.min_leg_percent >= strictest;
    if (!sol.found || !is_triangle(sol) || is_strict != strict) continue;
    if (!best || sol.score > best->score) best = &sol;
  }
  return best;
}

std::vector<Plate> xc_plates(const XcScore& s, const std::string& prefix) {
  auto shared = std::make_shared<const XcScore>(s);
  std::vector<Plate> plates;
  plates.push_back({prefix + "map", "Track and best solution",
                    "The track coloured by altitude on a local azimuthal equidistant projection, "
                    "with the best solution's legs, turnpoints and closing segment.",
                    kXcMapW, kXcMapH,
                    [shared](cairo_t* cr) { draw_xc_map(cr, *shared, kXcMapW, kXcMapH); }});
  if (s.search) {
    plates.push_back({prefix + "tree", "Bounding-rectangle tree and branch and bound",
                      "Boxes of several levels of the rectangle tree, and the boxes of the search "
                      "nodes the branch and bound expanded or pruned.",
                      kXcTreeW, kXcTreeH,
                      [shared](cairo_t* cr) { draw_xc_tree(cr, *shared, kXcTreeW, kXcTreeH); }});
  }
  plates.push_back({prefix + "triangles", "Scored triangles",
                    "The best flat and FAI triangles with leg lengths and shares of the perimeter "
                    "against the " +
                        percent_label(strictest_min_leg_percent(s)) + " FAI condition.",
                    kXcTrianglesW, kXcTrianglesH, [shared](cairo_t* cr) {
                      draw_xc_triangles(cr, *shared, kXcTrianglesW, kXcTrianglesH);
                    }});
  plates.push_back({prefix + "barogram", "Barogram",
                    "Altitude against time with the times of the turnpoints and closing points.",
                    kXcBarogramW, kXcBarogramH, [shared](cairo_t* cr) {
                      draw_xc_barogram(cr, *shared, kXcBarogramW, kXcBarogramH);
                    }});
  plates.push_back(track_3d_plate(shared, prefix + "track-3d"));
  return plates;
}

}  // namespace optiline::render
