#pragma once
/** Drawing vocabulary shared by every 2-D plate: colours, text, axes with nice ticks, legends,
 *  colour bars and scale bars. All sizes are in pixels of the fixed plate canvas. */
#include <cairo.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/text.hpp"

namespace optiline::render {

/** An sRGB colour, components in [0, 1]. */
struct Rgb {
  double r = 0, g = 0, b = 0;
};

/** The plate palette: one meaning per colour across all plates. */
namespace palette {
inline constexpr Rgb kInk{0.12, 0.14, 0.17};         ///< text and axes
inline constexpr Rgb kMuted{0.42, 0.45, 0.50};       ///< secondary text
inline constexpr Rgb kGrid{0.89, 0.90, 0.92};        ///< grid lines
inline constexpr Rgb kPanel{0.975, 0.98, 0.985};     ///< plot background
inline constexpr Rgb kBest{0.80, 0.12, 0.16};        ///< the optimal / best answer
inline constexpr Rgb kReference{0.12, 0.38, 0.75};   ///< the comparison (no-elimination) line
inline constexpr Rgb kTrack{0.35, 0.38, 0.42};       ///< a flight track
inline constexpr Rgb kAccent{0.95, 0.55, 0.10};      ///< highlights (closing gap, pruned) as marks
inline constexpr Rgb kAccentText{0.70, 0.33, 0.02};  ///< the accent as text (5.0:1 on white)
inline constexpr Rgb kGood{0.13, 0.55, 0.30};        ///< condition met, as marks
inline constexpr Rgb kGoodText{0.08, 0.45, 0.22};    ///< condition met, as text (5.9:1 on white)
inline constexpr Rgb kLeftPole{0.85, 0.10, 0.12};    ///< gate passed on the left (red)
inline constexpr Rgb kRightPole{0.10, 0.30, 0.80};   ///< gate passed on the right (blue)
inline constexpr Rgb kCorridor{0.91, 0.95, 1.0};     ///< the skiable corridor of a course (fill)
inline constexpr Rgb kCorridorEdge{0.45, 0.55, 0.70};  ///< the corridor's edges
inline constexpr Rgb kMeshNode{0.38, 0.42, 0.50};      ///< a mesh node
inline constexpr Rgb kPaper{1, 1, 1};                  ///< the canvas white: casings, knock-outs
}  // namespace palette

/** Sets the source colour with an alpha. */
void set_color(cairo_t* cr, Rgb c, double alpha = 1.0);

/** Colour of a value t in [0, 1] on the speed/altitude colour map (dark blue to dark red,
 *  perceptually ordered, legible on white). */
Rgb colormap(double t);

/** A rectangle in canvas pixels. */
struct Frame {
  double x = 0, y = 0, w = 0, h = 0;
};

/** Horizontal text alignment around the anchor. */
enum class HAlign { kLeft, kCenter, kRight };
/** Vertical text alignment around the anchor. */
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

/** Text style: size in px, weight, colour. */
struct TextStyle {
  double size_px = 13;
  bool bold = false;
  Rgb color = palette::kInk;
};

/** Draws UTF-8 text anchored at (x, y), optionally rotated by `angle_rad` about the anchor. */
void draw_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
               HAlign h = HAlign::kLeft, VAlign v = VAlign::kBaseline, double angle_rad = 0);

/** Advance width of the text in px. */
double text_width(cairo_t* cr, const std::string& text, const TextStyle& style);

/** Draws text on a white, slightly transparent box so it stays legible over data; returns the
 *  box (x, y, w, h) it covered. Labels that describe a point go through LabelPlacer instead. */
Frame draw_label(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
                 HAlign h = HAlign::kLeft, VAlign v = VAlign::kMiddle);

/** `text` shortened with an ellipsis to at most `max_w` px in `style`. */
std::string fit_text(cairo_t* cr, const std::string& text, const TextStyle& style, double max_w);

/** Fills the whole canvas white and draws the plate title and subtitle at the top. */
void draw_plate_header(cairo_t* cr, int width_px, int height_px, const std::string& title,
                       const std::string& subtitle);

/** A data-to-pixel mapping for a plot frame (y up unless `y_down`). */
struct Axes {
  Frame frame;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  bool y_down = false;  ///< data y grows downwards on the canvas
  /** Canvas x of data x. */
  double px(double x) const { return frame.x + (x - x_min) / (x_max - x_min) * frame.w; }
  /** Canvas y of data y. */
  double py(double y) const {
    const double f = (y - y_min) / (y_max - y_min);
    return y_down ? frame.y + f * frame.h : frame.y + frame.h - f * frame.h;
  }
};

/** Ticks at 1, 2 or 5 times a power of ten covering [lo, hi], about `target` of them. */
std::vector<double> nice_ticks(double lo, double hi, int target);

/** Widens [lo, hi] to the enclosing nice tick values (and pads a zero-width range). */
void nice_range(double& lo, double& hi, int target);

using core::format_fixed;  // core/text.hpp: the one fixed-precision formatter

/** The one duration format of plates and report: "h:mm:ss" ("n/a" when negative or NaN). */
std::string duration_hms(double seconds);

/** "HH:MM:SS" (or "HH:MM" without `seconds`) of an ISO 8601 time ("2022-07-16T12:34:56Z") or of
 *  a time alone ("12:34:56Z"), by core::clock_text; other text is returned as given. */
std::string time_of_day(const std::string& iso, bool seconds = true);

/** Decimals that show the step of `ticks` exactly (0 to 4). */
int tick_decimals(const std::vector<double>& ticks);

/** How the axes are drawn: labels with units, optional tick labeller. */
struct AxesStyle {
  std::string x_label, y_label;
  int x_ticks = 8, y_ticks = 6;
  std::function<std::string(double)> x_format;  ///< empty: fixed decimals from the tick step
  std::function<std::string(double)> y_format;
  std::vector<double> x_tick_values;  ///< explicit x ticks (empty: nice ticks)
  bool grid = true;
  bool panel = true;  ///< fill the frame with the panel colour first
};

/** Draws panel, grid, frame, ticks, tick labels and axis labels. */
void draw_axes(cairo_t* cr, const Axes& axes, const AxesStyle& style);

/** Saves the Cairo state for one scope and restores it on exit (Mapnik's cairo_save_restore). */
class SavedState {
 public:
  explicit SavedState(cairo_t* cr);
  ~SavedState();
  SavedState(const SavedState&) = delete;
  SavedState& operator=(const SavedState&) = delete;

 private:
  cairo_t* cr_;
};

/** Clips drawing to a frame for one scope; the previous clip comes back on exit. */
class ClipTo {
 public:
  ClipTo(cairo_t* cr, const Frame& f);

 private:
  SavedState saved_;
};

/** How a mark (and its legend entry) is drawn. */
enum class LegendMark {
  kLine,
  kDashed,
  kDot,
  kBox,
  kHollowBox,
  kGradient,
  kGradientCased,   ///< line in the colour map with a dark casing (the optimal ski line)
  kGradientDashed,  ///< dashed line in the colour map (a second line coloured by value)
  kChequer,         ///< black-and-white chequered bar (a finish line)
  kSquare,          ///< filled square marker
  kTriangleUp,      ///< filled triangle pointing up (take-off)
  kTriangleDown,    ///< filled triangle pointing down (landing)
  kTriangleRight,   ///< filled triangle pointing right, down the fall line (a ski start)
  kRing,            ///< hollow ring with a white halo (a place on a line: where it skids)
};

/** One kind of mark on a plate: the plate draws it and its legend entry from this one object,
 *  so the two cannot disagree. */
struct MarkStyle {
  Rgb color;
  LegendMark mark = LegendMark::kLine;
  double width = 2.5;  ///< line width, or marker radius, px
};

/** One legend entry. */
struct LegendItem {
  std::string label;
  Rgb color;
  LegendMark mark = LegendMark::kLine;
  double width = 2.5;  ///< line width or dot radius, px
  LegendItem() = default;
  LegendItem(std::string l, Rgb c, LegendMark m, double w)
      : label(std::move(l)), color(c), mark(m), width(w) {}
  /** The entry of a mark style. */
  LegendItem(std::string l, const MarkStyle& s)
      : label(std::move(l)), color(s.color), mark(s.mark), width(s.width) {}
};

/** Draws a point marker (kDot, kSquare, kTriangleUp, kTriangleDown, kTriangleRight) centred at
 *  (x, y), filled in the style's colour with a white rim; kRing: a ring of that radius. */
void draw_marker(cairo_t* cr, double x, double y, const MarkStyle& style);

/** Sets colour, width and dash of a line mark (kLine, kDashed) before a stroke. */
void use_line_style(cairo_t* cr, const MarkStyle& style, double alpha = 1.0);

/** Draws a legend box with its top-left corner at (x, y); returns its height in px. When
 *  `right_align` is set, x is the box's right edge. */
double draw_legend(cairo_t* cr, double x, double y, const std::vector<LegendItem>& items,
                   bool right_align = false);

/** Draws legend entries in one row starting at (x, y) (y: the row's middle); returns its width. */
double draw_legend_row(cairo_t* cr, double x, double y, const std::vector<LegendItem>& items);

/** Size of the legend draw_legend would draw. */
Frame legend_size(cairo_t* cr, const std::vector<LegendItem>& items);

/** Vertical colour bar for [v_min, v_max] with ticks and a label (units). */
void draw_colorbar(cairo_t* cr, const Frame& f, double v_min, double v_max,
                   const std::string& label);

/** Horizontal colour bar for [v_min, v_max], ticks below and the label (units) above. */
void draw_colorbar_h(cairo_t* cr, const Frame& f, double v_min, double v_max,
                     const std::string& label);

/** Horizontal scale bar of a nice length that is at most `max_px` long, at (x, y) left-bottom. */
void draw_scale_bar(cairo_t* cr, double x, double y, double px_per_unit, double max_px,
                    const std::string& unit);

/** Draws a polyline through points (no stroke style changes). */
void path_polyline(cairo_t* cr, const std::vector<double>& xs, const std::vector<double>& ys);

}  // namespace optiline::render
