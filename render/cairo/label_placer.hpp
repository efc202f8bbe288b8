#pragma once
/** The one label placer of every plate (2-D plates and the Cairo overlays of the 3-D plates).
 *  Labels are placed greedily in the order they were added, each at the first free candidate
 *  position around its anchor (eight directions on growing rings): never over another label, a
 *  reserved box (legend, colour bar, panel text) or a marker, never outside the bounds, and as
 *  far as possible off the drawn lines it does not label. A label moved past the first ring gets
 *  a leader line back to its anchor. Every placed box can be read back (tests assert that no
 *  two overlap and none leaves the canvas). */
#include <cairo.h>

#include <string>
#include <vector>

#include "render/cairo/draw.hpp"

namespace optiline::render {

/** An axis-aligned box in canvas px (x0 <= x1, y0 <= y1). */
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  /** True when the two boxes share interior area. */
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  /** True when `o` lies inside this box. */
  bool contains(const Box& o) const {
    return o.x0 >= x0 - 1e-9 && o.x1 <= x1 + 1e-9 && o.y0 >= y0 - 1e-9 && o.y1 <= y1 + 1e-9;
  }
};

/** The box of a Frame. */
inline Box box_of(const Frame& f) { return {f.x, f.y, f.x + f.w, f.y + f.h}; }

/** Where a label sits and whether it needed a leader line. */
struct PlacedLabel {
  std::string text;
  Box box;              ///< the label's white box, canvas px
  double anchor_x = 0;  ///< the point it describes
  double anchor_y = 0;
  bool leader = false;  ///< moved away from its anchor; a leader line joins them
  bool clean = true;    ///< no overlap with labels, reserved boxes or markers was needed
  bool drawn = true;    ///< false: an optional label with no free place, left out
};

/** Greedy label placement over one plate (see the file comment). */
class LabelPlacer {
 public:
  /** Labels stay inside `bounds` (usually the canvas or a plot frame). */
  LabelPlacer(cairo_t* cr, const Frame& bounds);

  /** Reserves a box no label may cover (legend, colour bar, header, fixed text). */
  void reserve(const Box& box);
  /** Reserves a marker disc of radius `r` at (x, y). */
  void reserve_marker(double x, double y, double r);
  /** A drawn polyline labels should keep off (a soft cost: a crowded plot may need to cross). */
  void avoid_line(const std::vector<double>& xs, const std::vector<double>& ys,
                  double half_width = 2);
  /** A drawn straight segment labels should keep off. */
  void avoid_segment(double x0, double y0, double x1, double y1, double half_width = 2);

  /** Queues a label describing the point (ax, ay); `gap` is its preferred distance in px. The
   *  first candidate is `prefer` (e.g. to the right of a turnpoint), then the other seven
   *  directions, then the same on rings up to 8.5 times farther out. An `optional` label
   *  (e.g. one of 30 gate numbers) that finds no free place is left out instead of being
   *  forced over another. Returns the label's index. */
  std::size_t add(const std::string& text, const TextStyle& style, double ax, double ay,
                  double gap = 9, int prefer = 0, bool optional = false);

  /** Places every queued label and draws it (white box, text, leader lines). Call once. */
  void draw();

  /** The placed labels, in the order they were added (valid after draw()). */
  const std::vector<PlacedLabel>& placed() const { return placed_; }

  /** Candidate directions, counter-clockwise from east: 0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S,
   *  7 SE. */
  static constexpr int kEast = 0, kNorthEast = 1, kNorth = 2, kNorthWest = 3, kWest = 4,
                       kSouthWest = 5, kSouth = 6, kSouthEast = 7;

 private:
  struct Request {
    std::string text;
    TextStyle style;
    double ax, ay, gap;
    int prefer;
    bool optional;
    double w, h;  // the label box size
  };
  struct Segment {
    double x0, y0, x1, y1, half_width;
  };
  double line_cost(const Box& b) const;
  bool hard_free(const Box& b) const;

  cairo_t* cr_;
  Box bounds_;
  std::vector<Box> reserved_;
  std::vector<Segment> segments_;
  std::vector<Request> requests_;
  std::vector<PlacedLabel> placed_;
};

/** One text box drawn by draw_text, for layout tests. */
struct TextRecord {
  std::string text;
  Box box;  ///< ink box of the text (rotated text: its axis-aligned bounds), canvas px
  Rgb color;
  int furniture = -1;  ///< index of the furniture whose drawing drew it, -1: none
};

/** One piece of plate furniture (legend, colour bar, scale bar, arrow), for layout tests. */
struct FurnitureRecord {
  std::string what;  ///< "legend", "scale bar", ...
  Box box;           ///< its drawing and its own texts, canvas px
};

/** While one of these lives, every draw_text on this thread is recorded, and every piece of
 *  furniture (FurnitureScope) with it (tests of layout: no two text boxes overlap, none leaves
 *  the canvas, no furniture covers another or a text not its own). */
class TextRecorder {
 public:
  TextRecorder();
  ~TextRecorder();
  TextRecorder(const TextRecorder&) = delete;
  TextRecorder& operator=(const TextRecorder&) = delete;
  /** The texts drawn so far. */
  const std::vector<TextRecord>& texts() const { return texts_; }
  /** The furniture drawn so far. */
  const std::vector<FurnitureRecord>& furniture() const { return furniture_; }
  /** Called by draw_text (no-op when no recorder is active on this thread). */
  static void record(const std::string& text, const Box& box, Rgb color);

 private:
  friend class FurnitureScope;
  std::vector<TextRecord> texts_;
  std::vector<FurnitureRecord> furniture_;
  int open_furniture_ = -1;  ///< the outermost FurnitureScope alive, -1: none
  TextRecorder* previous_ = nullptr;
};

/** Marks the drawing of one piece of furniture while it lives: the texts drawn meanwhile are
 *  its own, and its box is the union of those texts and the boxes given to include(). A scope
 *  opened inside another adds to the outer one (a scale bar in its white box is one piece).
 *  Does nothing when no TextRecorder is active. */
class FurnitureScope {
 public:
  explicit FurnitureScope(const std::string& what);
  ~FurnitureScope();
  FurnitureScope(const FurnitureScope&) = delete;
  FurnitureScope& operator=(const FurnitureScope&) = delete;
  /** Adds a drawn box (the legend's frame, the bar, the arrow's triangle) to the piece. */
  void include(const Box& box);

 private:
  bool outermost_ = false;
};

/** WCAG 2 contrast ratio of two sRGB colours (1 to 21). */
double contrast_ratio(Rgb a, Rgb b);

/** True when the segment (x0, y0)-(x1, y1) meets the box (Liang-Barsky clipping). */
bool segment_meets(const Box& b, double x0, double y0, double x1, double y1);

}  // namespace optiline::render
