// The airspace layers of the XC plates (design note src/xc/AIRSPACE.md): on the map, each
// airspace near the track filled by class, violated ones outlined with the deepest incursion
// marked; on the barogram, a band from floor to ceiling while the track was inside it
// horizontally. Drawn only from the score's airspace check (model::XcAirspaceCheck).
#include <algorithm>
#include <cctype>
#include <set>

#include "render/xc_plate_parts.hpp"

namespace optiline::render::xc_parts {
namespace {

/** The colour group of a class label ("D (CTR)", "R", "UNCLASSIFIED (DANGER)"). */
struct ClassGroup {
  const char* name;
  Rgb color;
};

const ClassGroup& class_group(const std::string& cls) {
  static const ClassGroup kGroups[] = {
      {"prohibited / restricted", {0.80, 0.10, 0.20}},
      {"danger", {0.92, 0.50, 0.05}},
      {"CTR (class D)", {0.15, 0.35, 0.80}},
      {"TMA / CTA (class A-C, E)", {0.50, 0.25, 0.70}},
      {"other", {0.40, 0.45, 0.50}},
  };
  std::string u;
  for (char c : cls) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const std::string first = u.substr(0, u.find(' '));
  auto has = [&](const char* w) { return u.find(w) != std::string::npos; };
  if (first == "P" || first == "R" || has("PROHIBITED") || has("RESTRICTED")) return kGroups[0];
  if (first == "Q" || has("DANGER")) return kGroups[1];
  if (first == "D" || first == "CTR" || has("CTR")) return kGroups[2];
  if (first == "A" || first == "B" || first == "C" || first == "E" || has("TMA") || has("CTA")) {
    return kGroups[3];
  }
  return kGroups[4];
}

const MarkStyle kViolatedOutline{palette::kBest, LegendMark::kLine, 2.5};
const MarkStyle kIncursion{palette::kBest, LegendMark::kRing, 7};

}  // namespace

void draw_airspace_map(cairo_t* cr, const MapView& v, const XcScore& s) {
  if (!s.airspace) return;
  for (const model::XcAirspaceShape& sh : s.airspace->shapes) {
    if (sh.lat.size() < 3) continue;
    SavedState saved(cr);
    for (std::size_t i = 0; i < sh.lat.size(); ++i) {
      double x = 0, y = 0;
      v.to_px(sh.lat[i], sh.lon[i], x, y);
      if (i == 0)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
    const Rgb c = class_group(sh.cls).color;
    set_color(cr, c, sh.violated ? 0.28 : 0.12);
    cairo_fill_preserve(cr);
    if (sh.violated) {
      use_line_style(cr, kViolatedOutline);
    } else {
      set_color(cr, c, 0.7);
      cairo_set_line_width(cr, 1);
    }
    cairo_stroke(cr);
  }
  for (const model::XcAirspaceViolation& vi : s.airspace->violations) {
    double x = 0, y = 0;
    v.to_px(vi.deepest_lat, vi.deepest_lon, x, y);
    draw_marker(cr, x, y, kIncursion);
  }
}

void add_airspace_map_legend(const XcScore& s, std::vector<LegendItem>& items) {
  if (!s.airspace || s.airspace->shapes.empty()) return;
  std::set<const ClassGroup*> seen;
  for (const auto& sh : s.airspace->shapes) {
    const ClassGroup& g = class_group(sh.cls);
    if (seen.insert(&g).second)
      items.emplace_back(std::string("airspace: ") + g.name, g.color, LegendMark::kBox, 6);
  }
  if (!s.airspace->violations.empty()) {
    items.emplace_back("violated airspace (" + std::to_string(s.airspace->violations.size()) + ")",
                       kViolatedOutline);
    items.emplace_back("deepest incursion", kIncursion);
  }
}

void draw_airspace_bands(cairo_t* cr, const Axes& a, const XcScore& s,
                         std::vector<LegendItem>& items) {
  if (!s.airspace) return;
  bool any = false, violated = false;
  ClipTo clip(cr, a.frame);
  for (const model::XcAirspaceShape& sh : s.airspace->shapes) {
    if (sh.skipped || sh.spans.empty()) continue;
    const double top = sh.ceiling_m ? a.py(*sh.ceiling_m) : a.frame.y;
    const double bottom = sh.floor_m ? a.py(*sh.floor_m) : a.frame.y + a.frame.h;
    const Rgb c = class_group(sh.cls).color;
    for (const model::XcAirspaceSpan& sp : sh.spans) {
      const double x0 = a.px(static_cast<double>(sp.from_t_s));
      const double x1 = std::max(x0 + 1, a.px(static_cast<double>(sp.to_t_s)));
      SavedState saved(cr);
      cairo_rectangle(cr, x0, top, x1 - x0, bottom - top);
      set_color(cr, c, sh.violated ? 0.30 : 0.14);
      cairo_fill_preserve(cr);
      if (sh.violated) {
        use_line_style(cr, kViolatedOutline, 0.9);
      } else {
        set_color(cr, c, 0.6);
        cairo_set_line_width(cr, 0.8);
      }
      cairo_stroke(cr);
      if (sh.violated && x1 - x0 > 60) {
        const TextStyle st{10.5, true, text_color(palette::kBest)};
        draw_text(cr, x0 + 3, std::max(top, a.frame.y) + 13, fit_text(cr, sh.name, st, x1 - x0 - 6),
                  st);
      }
    }
    any = true;
    violated = violated || sh.violated;
  }
  if (any)
    items.emplace_back("airspace band (floor to ceiling)", palette::kMuted, LegendMark::kBox, 6);
  if (violated) items.emplace_back("violated airspace", kViolatedOutline);
}

}  // namespace optiline::render::xc_parts
