#pragma once
/** Drawing vocabulary shared by every 2-D plate: colours, text, axes with nice ticks, legends,
 *  colour bars and scale bars. All sizes are in pixels of the fixed plate canvas. */
#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

namespace optiline::render {

/** An sRGB colour, components in [0, 1]. */
struct Rgb {
  double r = 0, g = 0, b = 0;
};

/** The plate palette: one meaning per colour across all plates. */
namespace palette {
inline constexpr Rgb kInk{0.12, 0.14, 0.17};        ///< text and axes
inline constexpr Rgb kMuted{0.42, 0.45, 0.50};      ///< secondary text
inline constexpr Rgb kGrid{0.89, 0.90, 0.92};       ///< grid lines
inline constexpr Rgb kPanel{0.975, 0.98, 0.985};    ///< plot background
inline constexpr Rgb kBest{0.80, 0.12, 0.16};       ///< the optimal / best answer
inline constexpr Rgb kReference{0.12, 0.38, 0.75};  ///< the comparison (no-elimination) line
inline constexpr Rgb kTrack{0.35, 0.38, 0.42};      ///< a flight track
inline constexpr Rgb kAccent{0.95, 0.55, 0.10};     ///< highlights (closing gap, pruned)
inline constexpr Rgb kGood{0.13, 0.55, 0.30};       ///< condition met
inline constexpr Rgb kLeftPole{0.85, 0.10, 0.12};   ///< gate passed on the left (red)
inline constexpr Rgb kRightPole{0.10, 0.30, 0.80};  ///< gate passed on the right (blue)
}  // namespace palette

/** Sets the source colour with an alpha. */
void set_color(cairo_t* cr, Rgb c, double alpha = 1.0);

/** Colour of a value t in [0, 1] on the speed/altitude colour map (dark blue to dark red,
 *  perceptually ordered, legible on white). */
Rgb colormap(double t);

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

/** Draws text on a white, slightly transparent box so it stays legible over data. */
void draw_label(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
                HAlign h = HAlign::kLeft, VAlign v = VAlign::kMiddle);

/** Fills the whole canvas white and draws the plate title and subtitle at the top. */
void draw_plate_header(cairo_t* cr, int width_px, int height_px, const std::string& title,
                       const std::string& subtitle);

/** A rectangle in canvas pixels. */
struct Frame {
  double x = 0, y = 0, w = 0, h = 0;
};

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

/** Formats a number with `decimals` digits after the point ("-0" becomes "0"). */
std::string fmt(double v, int decimals);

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

/** Clips drawing to the axes frame (pair with cairo_restore). */
void clip_to(cairo_t* cr, const Frame& f);

/** How a legend entry is drawn. */
enum class LegendMark { kLine, kDashed, kDot, kBox, kHollowBox, kGradient };

/** One legend entry. */
struct LegendItem {
  std::string label;
  Rgb color;
  LegendMark mark = LegendMark::kLine;
  double width = 2.5;  ///< line width or dot radius, px
};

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
