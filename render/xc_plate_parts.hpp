#pragma once
/** What the XC plates (xc_*_plate.cpp) share, internal to render/: the map view of projected
 *  kilometres, the track and solution drawing, the marks (each drawn and listed in its legend
 *  from the same object) and the plates' draw functions. */
#include <cairo.h>

#include <string>
#include <vector>

#include "core/local_projection.hpp"
#include "model/xc_score.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"

namespace optiline::render::xc_parts {

using core::LocalProjection;
using model::XcPoint;
using model::XcScore;
using model::XcSolution;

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
                 const std::vector<double>& lon, double margin, double max_px_per_km = 0);

/** Lowest and highest track altitude, m (0 and 1 for a track without altitudes). */
double alt_lo(const XcScore& s);
double alt_hi(const XcScore& s);

/** Track coloured by altitude: consecutive segments of one colour bucket share a path, which
 *  keeps the SVG small for long flights. */
void draw_track(cairo_t* cr, const MapView& v, const XcScore& s, double width, bool by_altitude,
                double alpha);

/** The solution is a triangle (flat or FAI). */
bool is_triangle(const XcSolution& sol);

/** A leg share meets `threshold_percent` (shares are rounded to 0.01 %, so a share written as
 *  exactly the threshold meets it). */
bool meets_share(double percent, double threshold_percent);

/** A percentage as a rule writes it: "28%", "15%", "27.5%". */
std::string percent_label(double percent);

/** Draws a solution's legs, closing segment, turnpoints and ends; when `labels` is given, the
 *  markers are reserved there and the leg, turnpoint, end and closing labels are queued. With
 *  `share_percent` > 0 each leg is coloured by whether its share of the perimeter meets it. */
void draw_solution(cairo_t* cr, const MapView& v, const XcSolution& sol, const MarkStyle& legs,
                   LabelPlacer* labels, double share_percent);

/** "FAI triangle: 2 x 30.12 km = 60.24 pts" (or "...: none"), for legends and headers. */
std::string solution_line(const XcSolution& sol);

/** "pilot, date, glider" as far as the score knows them. */
std::string pilot_line(const XcScore& s);

/** Text colour for a mark colour: the accent and the green are darkened to read as text. */
Rgb text_color(Rgb c);

/** A one-pixel muted border on the pixel grid around a panel. */
void frame_border(cairo_t* cr, const Frame& f);

/** Fills a panel with the panel colour. */
void panel_fill(cairo_t* cr, const Frame& f);

/** A scored leg: every leg of every plate is one width, its colour says what it shows. */
inline MarkStyle leg_mark(Rgb color) { return {color, LegendMark::kLine, 3}; }

/** A fix the score uses (turnpoint, start, finish): one dot size on every plate. */
inline MarkStyle fix_mark(Rgb color) { return {color, LegendMark::kDot, 6}; }

/** The marks of the XC plates: each is drawn and listed in its legend from the same object. */
namespace mark {
inline const MarkStyle kLegs = leg_mark(palette::kBest);
inline const MarkStyle kLegMeetsShare = leg_mark(palette::kGood);
inline const MarkStyle kLegShortOfShare = leg_mark(palette::kAccent);
inline const MarkStyle kClosing{palette::kAccent, LegendMark::kDashed, 2.5};
inline const MarkStyle kTurnpoint = fix_mark(palette::kBest);
inline const MarkStyle kStart = fix_mark(palette::kGood);
inline const MarkStyle kFinish = fix_mark(palette::kInk);
inline const MarkStyle kClosingPoint{palette::kAccent, LegendMark::kSquare, 5};
inline const MarkStyle kTakeoff{palette::kGood, LegendMark::kTriangleUp, 7};
inline const MarkStyle kLanding{palette::kInk, LegendMark::kTriangleDown, 7};
inline const MarkStyle kTrackGrey{palette::kTrack, LegendMark::kLine, 1.2};
inline const MarkStyle kClaim{palette::kReference, LegendMark::kDashed, 2};
inline const MarkStyle kClaimPoint{palette::kReference, LegendMark::kHollowBox, 6};
}  // namespace mark

/** The track on a local map projection with the best solution, scale bar and north arrow. */
void draw_xc_map(cairo_t* cr, const XcScore& s, int width_px, int height_px);

/** Bounding-rectangle tree levels and the boxes the branch and bound expanded vs pruned. */
void draw_xc_tree(cairo_t* cr, const XcScore& s, int width_px, int height_px);

/** Best flat and FAI triangles side by side with leg shares against the rule set's strictest
 *  shortest-leg share (the FAI condition). */
void draw_xc_triangles(cairo_t* cr, const XcScore& s, int width_px, int height_px);

/** The airspaces near the track (render/xc_airspace_layer.cpp): filled by class, violated
 *  ones outlined, the deepest incursions marked; nothing without an airspace check. */
void draw_airspace_map(cairo_t* cr, const MapView& v, const XcScore& s);
/** The map legend entries of draw_airspace_map. */
void add_airspace_map_legend(const XcScore& s, std::vector<LegendItem>& items);
/** Barogram bands from floor to ceiling over the times the track was inside an airspace's
 *  boundary, with their legend entries. */
void draw_airspace_bands(cairo_t* cr, const Axes& a, const XcScore& s,
                         std::vector<LegendItem>& items);
/** Altitude against time with the turnpoint times. */
void draw_xc_barogram(cairo_t* cr, const XcScore& s, int width_px, int height_px);

}  // namespace optiline::render::xc_parts
