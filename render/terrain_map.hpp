#pragma once
/** The ground of a terrain course as the plates draw it (render/README.md §Terrain): heights read
 *  from model::SkiTerrainGrid, contour lines by marching squares, a Lambertian hillshade and a
 *  colour ramp by height. Shared by the course plate, the 3-D slope plate and the runs' profile. */
#include <cairo.h>

#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"

namespace optiline::render {

/** Whether the grid can be drawn: at least 2 x 2 nodes, positive finite spacing and one height
 *  per node (a result read from a file is checked when it is read; the plates draw no terrain
 *  from a grid that is not). */
bool grid_usable(const model::SkiTerrainGrid& g);

/** Height above the start at (x, y) course metres, bilinear between grid nodes and clamped to
 *  the grid, m. */
double grid_height(const model::SkiTerrainGrid& g, double x_m, double y_m);

/** Height of node (c, r) above the start, m. */
inline double node_height(const model::SkiTerrainGrid& g, int c, int r) {
  return g.z_m[static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) +
               static_cast<std::size_t>(c)];
}

/** Lowest and highest node, m above the start. */
struct HeightRange {
  double lo_m = 0, hi_m = 0;
};
HeightRange height_range(const model::SkiTerrainGrid& g);

/** The contour interval for a height range: the round step (1, 2 or 5 times a power of ten, at
 *  least 0.5 m) giving at most `max_lines` lines over it, m. */
double contour_interval(double range_m, int max_lines = 24);

/** One traced contour line: its level, whether it is an index contour (a multiple of five
 *  intervals, drawn heavier and labelled) and its points in course metres (x, y). */
struct ContourLine {
  double level_m = 0;  ///< absolute height (base_m + height above the start), m
  bool index = false;
  bool closed = false;  ///< a ring (first point repeated at the end)
  std::vector<double> xs, ys;
};

/** Every contour of the grid at the absolute levels k * interval_m (k an integer) within its
 *  height range, by marching squares (a cell's saddle decided by its centre's mean), segments
 *  joined into polylines: open lines run from one grid edge to another, rings close. Levels in
 *  ascending order, then lines in the order of their first grid edge: the same grid gives the
 *  same lines. A node exactly on a level counts as above it. */
std::vector<ContourLine> trace_contours(const model::SkiTerrainGrid& g, double interval_m);

/** The Lambertian shade of node (c, r), in [0, 1]: the grid normal (central differences) against
 *  a light 45 deg high from the upper left of the course plate (uphill and the skier's left, -x
 *  -y): the cartographic convention of light from the top left of the map as it is read. */
double hillshade(const model::SkiTerrainGrid& g, int c, int r);

/** The relief colour of a node: a pale ramp by height (t in [0, 1], low to high) darkened by its
 *  hillshade, light enough that the speed-coloured lines and the poles read on it. */
Rgb relief_color(double t, double shade);

/** The contour colour (a cartographic brown); index contours are drawn darker and heavier. */
inline constexpr Rgb kContourInk{0.55, 0.38, 0.22};

/** A polyline in canvas px that contour labels keep off (a ski line, a run). */
struct CanvasLine {
  std::vector<double> xs, ys;
};

/** An index contour's height label on a top view, canvas px. */
struct ContourLabel {
  std::string text;
  double x = 0, y = 0;  ///< centre
  Box box;
};

/** What the terrain layer of a top view drew: the contour interval, and the contour labels it
 *  placed (drawn by draw_contour_labels over the plate's other furniture; their boxes for the
 *  plate's own labels to keep off). */
struct TerrainLayer {
  double interval_m = 0;
  std::vector<ContourLabel> labels;
  /** The label boxes. */
  std::vector<Box> boxes() const;
};

/** The shaded relief and the contours of `g` on a top view whose data x is the course's y and
 *  data y its x (the course plate's strips and the runs-course plate), clipped to the grid and
 *  the frame. Index contours get their height in m, placed along the line where the label box
 *  keeps at least 6 px off every line of `avoid` and the `marks` (poles, gate lines, start,
 *  finish) and off the other contour labels; at most one per 320 px of line. */
TerrainLayer draw_terrain_top_view(cairo_t* cr, const Axes& a, const model::SkiTerrainGrid& g,
                                   const std::vector<CanvasLine>& avoid,
                                   const std::vector<CanvasLine>& marks);

/** Draws the labels draw_terrain_top_view placed (each on a pale box). */
void draw_contour_labels(cairo_t* cr, const TerrainLayer& layer);

/** The legend words of the contours: "contours every 2 m, index every 10 m (height, m)". */
std::string contour_legend_text(double interval_m);

}  // namespace optiline::render
