// The XC map plate: the track, the best solution, a graticule, scale and north arrow, and a claim.
#include "render/xc_plate_parts.hpp"

#include <algorithm>
#include <cmath>

namespace optiline::render::xc_parts {
namespace {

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
  FurnitureScope furniture("north arrow");
  furniture.include({x - 10, y - 25, x + 10, y + 9});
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

/** The projection's name and centre, for the map's corner. */
std::string projection_label(const LocalProjection& p) {
  const double la = p.lat0_deg(), lo = p.lon0_deg();
  return "azimuthal equidistant, centre " + format_fixed(std::abs(la), 3) +
         (la >= 0 ? "° N " : "° S ") + format_fixed(std::abs(lo), 3) + (lo >= 0 ? "° E" : "° W") +
         ", sphere R " + format_fixed(core::kFaiSphereRadiusKm, 0) + " km";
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

}  // namespace

/** Track on a local map projection with the best solution, scale bar and north arrow. */
void draw_xc_map(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Track and best solution: " + pilot_line(s),
                    solution_line(s.best) + " · rules " + s.rules.name + " " + s.rules.version +
                        " (" + model::json_name(s.rules.earth_model) + ") · status " +
                        model::json_name(s.status));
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
    draw_airspace_map(cr, v, s);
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
  {
    // The scale bar and the projection's name on one white box: one piece of furniture.
    FurnitureScope furniture("scale box");
    furniture.include({f.x + 10, f.y + f.h - 64, f.x + 260, f.y + f.h - 12});
    cairo_rectangle(cr, f.x + 10, f.y + f.h - 64, 250, 52);
    set_color(cr, {1, 1, 1}, 0.85);
    cairo_fill(cr);
    draw_scale_bar(cr, f.x + 24, f.y + f.h - 40, v.px_per_km, 200, "km");
    draw_text(cr, f.x + 18, f.y + f.h - 20, projection_label(proj), {10.5, false, palette::kMuted});
  }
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
  add_airspace_map_legend(s, items);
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

}  // namespace optiline::render::xc_parts
