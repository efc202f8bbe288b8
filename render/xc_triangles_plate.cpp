// The XC triangles plate: the best flat and FAI triangles with their leg shares.
#include "render/xc_plate_parts.hpp"

#include <algorithm>
#include <cmath>

#include "model/xc_arithmetic.hpp"
#include "model/xc_traits.hpp"
#include "render/xc_plates.hpp"

namespace optiline::render::xc_parts {

namespace {

/** The two panels' views side by side (flat left, FAI right), at one scale so the two
 *  triangles compare by eye; a panel without a triangle fits the track. */
std::vector<MapView> triangle_views(const XcScore& s, const XcSolution* const tris[2],
                                    int width_px) {
  const double gap = 30;
  const double pw = (width_px - 48.0 - gap) / 2;
  const auto proj = LocalProjection::centred_on(s.track.lat, s.track.lon);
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
  for (MapView& v : views) v.px_per_km = scale;
  return views;
}

/** One panel's map: the track, the triangle (when there is one) with its labels, the border and
 *  the scale bar. */
void draw_triangle_map(cairo_t* cr, const MapView& v, const XcScore& s, const XcSolution* t,
                       double share) {
  const Frame& f = v.frame;
  panel_fill(cr, f);
  LabelPlacer labels(cr, f);
  // The panel's own text (name, figures) and the scale bar keep the labels off.
  labels.reserve({f.x, f.y, f.x + f.w, f.y + 50});
  labels.reserve({f.x + 4, f.y + f.h - 34, f.x + 190, f.y + f.h});
  {
    ClipTo clip(cr, f);
    draw_track(cr, v, s, 1.1, false, 0.45);
    if (t) draw_solution(cr, v, *t, mark::kLegs, &labels, share);
  }
  frame_border(cr, f);
  draw_scale_bar(cr, f.x + 14, f.y + f.h - 14, v.px_per_km, 160, "km");
  labels.draw();
}

/** The triangle's score, closing gap and whether it is proven, on the panel's second line. */
void draw_triangle_facts(cairo_t* cr, const Frame& f, const XcSolution& t) {
  const bool proven = t.status == model::XcStatus::kOptimal;
  const TextStyle facts{12, false, proven ? palette::kInk : palette::kAccentText};
  draw_text(
      cr, f.x + 10, f.y + 42,
      fit_text(cr,
               model::score_formula(t) + " points; closing gap " + format_fixed(t.closing_km, 2) +
                   " km (limit " + format_fixed(t.closing_limit_km, 2) + " km)" +
                   // "dominated": the search proved only that this type cannot beat the
                   // best.
                   (proven ? std::string() : " · " + model::json_name(t.status) + ", not proven"),
               facts, f.w - 20),
      facts);
}

/** The leg shares as bars below the panel, against the reference share's line (none when the
 *  rules set no share), and the shortest leg's verdict. */
void draw_leg_share_bars(cairo_t* cr, const Frame& f, const XcSolution& t, double share) {
  const std::string share_text = percent_label(share);
  const double bx = f.x + 120, bw = f.w - 170, by = f.y + f.h + 28;
  double min_pct = 100;  // exact, so the line below rounds it once
  for (std::size_t k = 0; k < t.legs.size(); ++k) {
    min_pct = std::min(min_pct, model::leg_share_percent(t, k));
  }
  const double pct_max = 50;
  for (std::size_t k = 0; k < t.legs.size() && k < 3; ++k) {
    const double y = by + 30 * static_cast<double>(k);
    const auto& leg = t.legs[k];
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
              model::leg_share_text(t, k), {12, true, palette::kInk}, HAlign::kLeft,
              VAlign::kMiddle);
  }
  if (share <= 0) return;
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
            "shortest leg " + format_fixed(min_pct, 2) + "% " +
                (fai_ok ? "≥ " + share_text + ": meets" : "< " + share_text + ": fails") +
                " the FAI condition",
            {13, true, fai_ok ? palette::kGoodText : palette::kAccentText}, HAlign::kLeft,
            VAlign::kMiddle);
}

}  // namespace

/** Best flat and FAI triangles side by side with leg shares against the rule set's FAI
 *  shortest-leg share (model::fai_min_leg_percent). */
void draw_xc_triangles(cairo_t* cr, const XcScore& s, int width_px, int height_px) {
  // The reference share is the rule set's FAI condition (28% in every built-in set); both panels
  // are measured against it.
  const double share = model::fai_min_leg_percent(s);
  draw_plate_header(cr, width_px, height_px, "Scored triangles: " + pilot_line(s),
                    share > 0 ? "best flat and FAI triangles at the same scale; an FAI triangle "
                                "needs its shortest leg to be at least " +
                                    percent_label(share) + " of the perimeter"
                              : "best triangles at the same scale; no triangle type of these "
                                "rules sets a shortest-leg share");
  const XcSolution* const tris[2] = {best_triangle(s, false), best_triangle(s, true)};
  const char* names[2] = {"Flat triangle", "FAI triangle"};
  const std::vector<MapView> views = triangle_views(s, tris, width_px);
  for (int i = 0; i < 2; ++i) {
    const Frame& f = views[i].frame;
    const XcSolution* t = tris[i];
    draw_triangle_map(cr, views[i], s, t, share);
    draw_text(cr, f.x + 10, f.y + 22, t ? (t->name.empty() ? names[i] : t->name) : names[i],
              {15, true, palette::kInk});
    if (!t) {
      draw_label(cr, f.x + f.w / 2, f.y + f.h / 2,
                 std::string("no valid ") + (i == 0 ? "flat" : "FAI") + " triangle in this flight",
                 {15, true, palette::kMuted}, HAlign::kCenter, VAlign::kMiddle);
      continue;
    }
    draw_triangle_facts(cr, f, *t);
    draw_leg_share_bars(cr, f, *t, share);
  }
}

}  // namespace optiline::render::xc_parts
