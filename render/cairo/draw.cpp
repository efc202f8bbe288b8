#include "render/cairo/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/font.hpp"
#include "render/cairo/label_placer.hpp"

namespace optiline::render {

void set_color(cairo_t* cr, Rgb c, double alpha) {
  if (alpha >= 1.0) {
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
  } else {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
  }
}

Rgb colormap(double t) {
  // Turbo (A. Mikhailov, Google, 2019) polynomial fit, with its darkest and palest ends cut off
  // so every value reads on a white background.
  t = std::clamp(t, 0.0, 1.0);
  const double u = 0.08 + 0.86 * t;
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  Rgb c;
  c.r = 0.13572138 + 4.61539260 * u - 42.66032258 * u2 + 132.13108234 * u3 - 152.94239396 * u4 +
        59.28637943 * u5;
  c.g = 0.09140261 + 2.19418839 * u + 4.84296658 * u2 - 14.18503333 * u3 + 4.27729857 * u4 +
        2.82956604 * u5;
  c.b = 0.10667330 + 12.64194608 * u - 60.58204836 * u2 + 110.36276771 * u3 - 89.90310912 * u4 +
        27.34824973 * u5;
  // Darken the bright yellow-green middle a little for contrast against white.
  const double lum = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
  if (lum > 0.62) {
    const double k = 0.62 / lum;
    c.r *= k, c.g *= k, c.b *= k;
  }
  c.r = std::clamp(c.r, 0.0, 1.0);
  c.g = std::clamp(c.g, 0.0, 1.0);
  c.b = std::clamp(c.b, 0.0, 1.0);
  return c;
}

namespace {
void select(cairo_t* cr, const TextStyle& style) {
  use_font(cr, style.size_px, style.bold ? FontWeight::kBold : FontWeight::kRegular);
}
}  // namespace

double text_width(cairo_t* cr, const std::string& text, const TextStyle& style) {
  select(cr, style);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
               HAlign h, VAlign v, double angle_rad) {
  if (text.empty()) return;
  select(cr, style);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  double dx = 0;
  if (h == HAlign::kCenter) dx = -ext.x_advance / 2;
  if (h == HAlign::kRight) dx = -ext.x_advance;
  // Vertical placement from the font's ascent, not the glyphs', so labels line up.
  const double cap = fe.ascent * 0.72;
  double dy = 0;
  if (v == VAlign::kTop) dy = cap;
  if (v == VAlign::kMiddle) dy = cap / 2;
  if (v == VAlign::kBottom) dy = -fe.descent * 0.5;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (angle_rad != 0) cairo_rotate(cr, angle_rad);
  cairo_move_to(cr, dx, dy);
  set_color(cr, style.color);
  {
    // The ink box in canvas px, for layout tests (TextRecorder).
    double xs[4] = {dx + ext.x_bearing, dx + ext.x_bearing + ext.width, dx + ext.x_bearing,
                    dx + ext.x_bearing + ext.width};
    double ys[4] = {dy + ext.y_bearing, dy + ext.y_bearing, dy + ext.y_bearing + ext.height,
                    dy + ext.y_bearing + ext.height};
    Box b{1e300, 1e300, -1e300, -1e300};
    for (int i = 0; i < 4; ++i) {
      cairo_user_to_device(cr, &xs[i], &ys[i]);
      b = {std::min(b.x0, xs[i]), std::min(b.y0, ys[i]), std::max(b.x1, xs[i]),
           std::max(b.y1, ys[i])};
    }
    TextRecorder::record(text, b, style.color);
  }
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
}

Frame draw_label(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
                 HAlign h, VAlign v) {
  const double w = text_width(cr, text, style);
  const double hh = style.size_px * 1.05;
  double x0 = x;
  if (h == HAlign::kCenter) x0 -= w / 2;
  if (h == HAlign::kRight) x0 -= w;
  double ymid = y;
  if (v == VAlign::kTop) ymid = y + hh / 2;
  if (v == VAlign::kBaseline) ymid = y - style.size_px * 0.36;
  if (v == VAlign::kBottom) ymid = y - hh / 2;
  cairo_rectangle(cr, x0 - 3, ymid - hh / 2 - 1, w + 6, hh + 2);
  set_color(cr, {1, 1, 1}, 0.85);
  cairo_fill(cr);
  draw_text(cr, x0, ymid, text, style, HAlign::kLeft, VAlign::kMiddle);
  return {x0 - 3, ymid - hh / 2 - 1, w + 6, hh + 2};
}

std::string fit_text(cairo_t* cr, const std::string& text, const TextStyle& style, double max_w) {
  if (text_width(cr, text, style) <= max_w) return text;
  // Cut at UTF-8 character boundaries until the text and the ellipsis fit.
  std::string cut = text;
  while (!cut.empty()) {
    do {
      cut.pop_back();
    } while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80);
    if (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0xC0) cut.pop_back();
    if (text_width(cr, cut + "…", style) <= max_w) return cut + "…";
  }
  return "…";
}

void draw_marker(cairo_t* cr, double x, double y, const MarkStyle& m) {
  const double r = m.width;
  if (m.mark == LegendMark::kRing) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    set_color(cr, {1, 1, 1});
    cairo_set_line_width(cr, 4.4);
    cairo_stroke_preserve(cr);
    set_color(cr, m.color);
    cairo_set_line_width(cr, 2);
    cairo_stroke(cr);
    return;
  }
  switch (m.mark) {
    case LegendMark::kSquare:
      cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
      break;
    case LegendMark::kTriangleUp:
      cairo_move_to(cr, x, y - 1.3 * r);
      cairo_line_to(cr, x + 1.15 * r, y + 0.8 * r);
      cairo_line_to(cr, x - 1.15 * r, y + 0.8 * r);
      cairo_close_path(cr);
      break;
    case LegendMark::kTriangleDown:
      cairo_move_to(cr, x, y + 1.3 * r);
      cairo_line_to(cr, x + 1.15 * r, y - 0.8 * r);
      cairo_line_to(cr, x - 1.15 * r, y - 0.8 * r);
      cairo_close_path(cr);
      break;
    case LegendMark::kTriangleRight:
      cairo_move_to(cr, x + 1.3 * r, y);
      cairo_line_to(cr, x - 0.8 * r, y - 1.15 * r);
      cairo_line_to(cr, x - 0.8 * r, y + 1.15 * r);
      cairo_close_path(cr);
      break;
    default:
      cairo_arc(cr, x, y, r, 0, 2 * M_PI);
      break;
  }
  set_color(cr, m.color);
  cairo_fill_preserve(cr);
  set_color(cr, {1, 1, 1});
  cairo_set_line_width(cr, std::min(1.8, 0.3 * r + 0.3));
  cairo_stroke(cr);
}

void use_line_style(cairo_t* cr, const MarkStyle& m, double alpha) {
  set_color(cr, m.color, alpha);
  cairo_set_line_width(cr, m.width);
  if (m.mark == LegendMark::kDashed) {
    const double dash[] = {2.4 * m.width + 1, 1.6 * m.width + 1};
    cairo_set_dash(cr, dash, 2, 0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

void draw_plate_header(cairo_t* cr, int width_px, int height_px, const std::string& title,
                       const std::string& subtitle) {
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
  cairo_rectangle(cr, 0, 0, width_px, height_px);
  set_color(cr, {1, 1, 1});
  cairo_fill(cr);
  // A long pilot or course name is cut with an ellipsis rather than run off the canvas; the
  // subtitle shrinks a little first.
  const TextStyle ts{21, true, palette::kInk};
  draw_text(cr, 24, 34, fit_text(cr, title, ts, width_px - 48.0), ts);
  TextStyle ss{13.5, false, palette::kMuted};
  while (ss.size_px > 11.5 && text_width(cr, subtitle, ss) > width_px - 48.0) ss.size_px -= 0.5;
  draw_text(cr, 24, 58, fit_text(cr, subtitle, ss, width_px - 48.0), ss);
}

namespace {
/** The 1, 2, 2.5 or 5 x 10^n step that cuts [lo, hi] into about `target` parts. */
double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  double step = 10 * mag;
  if (norm <= 1.0)
    step = mag;
  else if (norm <= 2.0)
    step = 2 * mag;
  else if (norm <= 2.5)
    step = 2.5 * mag;
  else if (norm <= 5.0)
    step = 5 * mag;
  return step;
}
}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  const double step = nice_step(lo, hi, target);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0; i < 1000; ++i) {
    const double t = first + i * step;
    if (t > hi + step * 1e-9) break;
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

void nice_range(double& lo, double& hi, int target) {
  if (!(hi > lo)) {
    const double pad = std::max(1.0, std::abs(lo) * 0.05);
    lo -= pad;
    hi += pad;
  }
  const double step = nice_step(lo, hi, target);
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
}

std::string duration_hms(double s) {
  if (!(s >= 0)) return "n/a";
  const auto total = static_cast<long long>(std::llround(s));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, (total / 60) % 60, total % 60);
  return buf;
}

std::string time_of_day(const std::string& iso, bool seconds) {
  const auto s = core::seconds_of_day(iso);
  return s ? core::clock_text(*s, seconds) : iso;
}

int tick_decimals(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 1;
  const double step = std::abs(ticks[1] - ticks[0]);
  for (int d = 0; d <= 4; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return 4;
}

SavedState::SavedState(cairo_t* cr) : cr_(cr) { cairo_save(cr_); }

SavedState::~SavedState() { cairo_restore(cr_); }

ClipTo::ClipTo(cairo_t* cr, const Frame& f) : saved_(cr) {
  cairo_rectangle(cr, f.x, f.y, f.w, f.h);
  cairo_clip(cr);
}

void draw_axes(cairo_t* cr, const Axes& a, const AxesStyle& style) {
  const Frame& f = a.frame;
  if (style.panel) {
    cairo_rectangle(cr, f.x, f.y, f.w, f.h);
    set_color(cr, palette::kPanel);
    cairo_fill(cr);
  }
  const auto xt = style.x_tick_values.empty() ? nice_ticks(a.x_min, a.x_max, style.x_ticks)
                                              : style.x_tick_values;
  const auto yt = nice_ticks(std::min(a.y_min, a.y_max), std::max(a.y_min, a.y_max), style.y_ticks);
  const int xd = tick_decimals(xt), yd = tick_decimals(yt);
  cairo_set_line_width(cr, 1);
  if (style.grid) {
    set_color(cr, palette::kGrid);
    for (double t : xt) {
      const double x = std::round(a.px(t)) + 0.5;
      cairo_move_to(cr, x, f.y);
      cairo_line_to(cr, x, f.y + f.h);
    }
    for (double t : yt) {
      const double y = std::round(a.py(t)) + 0.5;
      cairo_move_to(cr, f.x, y);
      cairo_line_to(cr, f.x + f.w, y);
    }
    cairo_stroke(cr);
  }
  set_color(cr, palette::kMuted);
  cairo_rectangle(cr, std::round(f.x) + 0.5, std::round(f.y) + 0.5, std::round(f.w),
                  std::round(f.h));
  cairo_stroke(cr);
  const TextStyle tick_style{12, false, palette::kInk};
  for (double t : xt) {
    const double x = a.px(t);
    set_color(cr, palette::kMuted);
    cairo_move_to(cr, std::round(x) + 0.5, f.y + f.h);
    cairo_line_to(cr, std::round(x) + 0.5, f.y + f.h + 5);
    cairo_stroke(cr);
    draw_text(cr, x, f.y + f.h + 9, style.x_format ? style.x_format(t) : format_fixed(t, xd),
              tick_style, HAlign::kCenter, VAlign::kTop);
  }
  for (double t : yt) {
    const double y = a.py(t);
    set_color(cr, palette::kMuted);
    cairo_move_to(cr, f.x - 5, std::round(y) + 0.5);
    cairo_line_to(cr, f.x, std::round(y) + 0.5);
    cairo_stroke(cr);
    draw_text(cr, f.x - 9, y, style.y_format ? style.y_format(t) : format_fixed(t, yd), tick_style,
              HAlign::kRight, VAlign::kMiddle);
  }
  const TextStyle label_style{13, true, palette::kInk};
  draw_text(cr, f.x + f.w / 2, f.y + f.h + 40, style.x_label, label_style, HAlign::kCenter,
            VAlign::kBaseline);
  if (!style.y_label.empty()) {
    double max_w = 0;
    for (double t : yt) {
      max_w = std::max(
          max_w,
          text_width(cr, style.y_format ? style.y_format(t) : format_fixed(t, yd), tick_style));
    }
    draw_text(cr, f.x - max_w - 22, f.y + f.h / 2, style.y_label, label_style, HAlign::kCenter,
              VAlign::kBaseline, -M_PI / 2);
  }
}

namespace {
/** Draws the mark of one legend entry, 30 px wide, starting at mx on the row's middle. */
void draw_mark(cairo_t* cr, const LegendItem& it, double mx, double row) {
  const double mw = 30;
  cairo_save(cr);
  switch (it.mark) {
    case LegendMark::kLine:
    case LegendMark::kDashed: {
      use_line_style(cr, {it.color, it.mark, it.width});
      cairo_move_to(cr, mx, row);
      cairo_line_to(cr, mx + mw, row);
      cairo_stroke(cr);
      break;
    }
    case LegendMark::kDot:
    case LegendMark::kSquare:
    case LegendMark::kTriangleUp:
    case LegendMark::kTriangleDown:
    case LegendMark::kTriangleRight:
    case LegendMark::kRing:
      draw_marker(cr, mx + mw / 2, row, {it.color, it.mark, it.width});
      break;
    case LegendMark::kBox:
      set_color(cr, it.color, 0.35);
      cairo_rectangle(cr, mx + 4, row - 6, mw - 8, 12);
      cairo_fill_preserve(cr);
      set_color(cr, it.color);
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
      break;
    case LegendMark::kHollowBox:
      set_color(cr, it.color);
      cairo_set_line_width(cr, 1.5);
      cairo_rectangle(cr, mx + 4, row - 6, mw - 8, 12);
      cairo_stroke(cr);
      break;
    case LegendMark::kChequer:
      for (int i = 0; i < 6; ++i) {
        cairo_rectangle(cr, mx + i * mw / 6, row - 3, mw / 6, 3);
        set_color(cr, i % 2 ? palette::kInk : Rgb{1, 1, 1});
        cairo_fill(cr);
        cairo_rectangle(cr, mx + i * mw / 6, row, mw / 6, 3);
        set_color(cr, i % 2 ? Rgb{1, 1, 1} : palette::kInk);
        cairo_fill(cr);
      }
      set_color(cr, palette::kInk);
      cairo_set_line_width(cr, 0.8);
      cairo_rectangle(cr, mx, row - 3, mw, 6);
      cairo_stroke(cr);
      break;
    case LegendMark::kGradient:
    case LegendMark::kGradientCased:
    case LegendMark::kGradientDashed: {
      if (it.mark == LegendMark::kGradientDashed) {
        const double dash[] = {7, 5};
        cairo_set_dash(cr, dash, 2, 0);
      } else if (it.mark == LegendMark::kGradientCased) {
        // The optimal line is drawn with a dark casing; so is its legend swatch.
        set_color(cr, palette::kInk, 0.9);
        cairo_set_line_width(cr, it.width + 2.2);
        cairo_move_to(cr, mx, row);
        cairo_line_to(cr, mx + mw, row);
        cairo_stroke(cr);
      }
      auto pat = own_pattern(cairo_pattern_create_linear(mx, 0, mx + mw, 0), "legend gradient");
      for (int i = 0; i <= 8; ++i) {
        const Rgb c = colormap(i / 8.0);
        cairo_pattern_add_color_stop_rgb(pat.get(), i / 8.0, c.r, c.g, c.b);
      }
      cairo_set_source(cr, pat.get());
      cairo_set_line_width(cr, it.width);
      cairo_move_to(cr, mx, row);
      cairo_line_to(cr, mx + mw, row);
      cairo_stroke(cr);
      break;
    }
  }
  cairo_restore(cr);
}
}  // namespace

Frame legend_size(cairo_t* cr, const std::vector<LegendItem>& items) {
  const TextStyle st{12.5, false, palette::kInk};
  double w = 0;
  for (const auto& it : items) w = std::max(w, text_width(cr, it.label, st));
  return {0, 0, w + 58, 12.0 + 21.0 * static_cast<double>(items.size())};
}

double draw_legend(cairo_t* cr, double x, double y, const std::vector<LegendItem>& items,
                   bool right_align) {
  if (items.empty()) return 0;
  const TextStyle st{12.5, false, palette::kInk};
  const Frame size = legend_size(cr, items);
  if (right_align) x -= size.w;
  FurnitureScope furniture("legend");
  furniture.include({x, y, x + size.w + 1, y + size.h + 1});
  cairo_rectangle(cr, x + 0.5, y + 0.5, size.w, size.h);
  set_color(cr, {1, 1, 1}, 0.92);
  cairo_fill_preserve(cr);
  set_color(cr, palette::kGrid);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  double row = y + 16;
  for (const auto& it : items) {
    const double mx = x + 10, mw = 30;
    draw_mark(cr, it, mx, row);
    draw_text(cr, mx + mw + 8, row, it.label, st, HAlign::kLeft, VAlign::kMiddle);
    row += 21;
  }
  return size.h;
}

double draw_legend_row(cairo_t* cr, double x, double y, const std::vector<LegendItem>& items) {
  const TextStyle st{12.5, false, palette::kInk};
  FurnitureScope furniture("legend row");
  double cx = x;
  for (const auto& it : items) {
    furniture.include({cx, y - 7, cx + 30, y + 7});
    draw_mark(cr, it, cx, y);
    draw_text(cr, cx + 38, y, it.label, st, HAlign::kLeft, VAlign::kMiddle);
    cx += 38 + text_width(cr, it.label, st) + 22;
  }
  return cx - x;
}

namespace {
/** A colour bar's furniture name with its range, so layout tests can compare scales. */
std::string colour_bar_name(double v_min, double v_max) {
  return "colour bar " + format_fixed(v_min, 3) + " to " + format_fixed(v_max, 3);
}

/** The colour map filled into `f`, low values at the bottom (vertical) or left, framed. */
void fill_colormap(cairo_t* cr, const Frame& f, bool vertical) {
  auto pat = own_pattern(vertical ? cairo_pattern_create_linear(0, f.y + f.h, 0, f.y)
                                  : cairo_pattern_create_linear(f.x, 0, f.x + f.w, 0),
                         "colour bar");
  for (int i = 0; i <= 32; ++i) {
    const Rgb c = colormap(i / 32.0);
    cairo_pattern_add_color_stop_rgb(pat.get(), i / 32.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, f.x, f.y, f.w, f.h);
  cairo_set_source(cr, pat.get());
  cairo_fill_preserve(cr);
  set_color(cr, palette::kMuted);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
}
}  // namespace

void draw_colorbar(cairo_t* cr, const Frame& f, double v_min, double v_max,
                   const std::string& label) {
  FurnitureScope furniture(colour_bar_name(v_min, v_max));
  furniture.include({f.x - 0.5, f.y - 0.5, f.x + f.w + 4.5, f.y + f.h + 0.5});
  fill_colormap(cr, f, true);
  if (!(v_max > v_min)) v_max = v_min + 1;
  const auto ticks = nice_ticks(v_min, v_max, 5);
  const int d = tick_decimals(ticks);
  for (double t : ticks) {
    const double y = f.y + f.h - (t - v_min) / (v_max - v_min) * f.h;
    cairo_move_to(cr, f.x + f.w, std::round(y) + 0.5);
    cairo_line_to(cr, f.x + f.w + 4, std::round(y) + 0.5);
    cairo_stroke(cr);
    draw_text(cr, f.x + f.w + 7, y, format_fixed(t, d), {11.5, false, palette::kInk}, HAlign::kLeft,
              VAlign::kMiddle);
  }
  // Left-aligned with the bar, so a long label never reaches into a panel on its left.
  draw_text(cr, f.x, f.y - 10, label, {12.5, true, palette::kInk}, HAlign::kLeft,
            VAlign::kBaseline);
}

void draw_colorbar_h(cairo_t* cr, const Frame& f, double v_min, double v_max,
                     const std::string& label) {
  FurnitureScope furniture(colour_bar_name(v_min, v_max));
  furniture.include({f.x - 0.5, f.y - 0.5, f.x + f.w + 0.5, f.y + f.h + 4.5});
  fill_colormap(cr, f, false);
  if (!(v_max > v_min)) v_max = v_min + 1;
  const auto ticks = nice_ticks(v_min, v_max, 6);
  const int d = tick_decimals(ticks);
  for (double t : ticks) {
    const double x = f.x + (t - v_min) / (v_max - v_min) * f.w;
    cairo_move_to(cr, std::round(x) + 0.5, f.y + f.h);
    cairo_line_to(cr, std::round(x) + 0.5, f.y + f.h + 4);
    cairo_stroke(cr);
    draw_text(cr, x, f.y + f.h + 8, format_fixed(t, d), {11.5, false, palette::kInk},
              HAlign::kCenter, VAlign::kTop);
  }
  draw_text(cr, f.x, f.y - 8, label, {12.5, true, palette::kInk}, HAlign::kLeft, VAlign::kBaseline);
}

void draw_scale_bar(cairo_t* cr, double x, double y, double px_per_unit, double max_px,
                    const std::string& unit) {
  if (!(px_per_unit > 0)) return;
  const double max_units = max_px / px_per_unit;
  const double mag = std::pow(10.0, std::floor(std::log10(max_units)));
  double len = mag;
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * mag <= max_units) {
      len = m * mag;
      break;
    }
  }
  const double w = len * px_per_unit;
  FurnitureScope furniture("scale bar");
  furniture.include({x - 0.5, y - 6.5, x + w + 0.5, y + 0.5});
  // Alternating black/white halves, the cartographic convention.
  cairo_set_line_width(cr, 1);
  for (int i = 0; i < 4; ++i) {
    cairo_rectangle(cr, x + w * i / 4, y - 6, w / 4, 6);
    set_color(cr, i % 2 == 0 ? palette::kInk : Rgb{1, 1, 1});
    cairo_fill_preserve(cr);
    set_color(cr, palette::kInk);
    cairo_stroke(cr);
  }
  const TextStyle st{11.5, false, palette::kInk};
  const int d = len < 1 ? static_cast<int>(std::ceil(-std::log10(len) - 1e-9)) : 0;
  draw_text(cr, x, y - 10, "0", st, HAlign::kCenter, VAlign::kBaseline);
  draw_text(cr, x + w, y - 10, format_fixed(len, d) + " " + unit, st, HAlign::kCenter,
            VAlign::kBaseline);
}

void path_polyline(cairo_t* cr, const std::vector<double>& xs, const std::vector<double>& ys) {
  const std::size_t n = std::min(xs.size(), ys.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0)
      cairo_move_to(cr, xs[i], ys[i]);
    else
      cairo_line_to(cr, xs[i], ys[i]);
  }
}

}  // namespace optiline::render
