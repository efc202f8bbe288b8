#include "render/xc_plates.hpp"

#include <memory>

#include "render/gl/track_scene.hpp"
#include "render/xc_plate_parts.hpp"

namespace optiline::render {
namespace {

using model::XcScore;
using model::XcSolution;
using namespace xc_parts;

/** Map plate canvas, px. */
constexpr int kXcMapW = 1400, kXcMapH = 900;
/** Tree and search plate canvas, px. */
constexpr int kXcTreeW = 1400, kXcTreeH = 900;
/** Triangles plate canvas, px. */
constexpr int kXcTrianglesW = 1400, kXcTrianglesH = 780;
/** Barogram plate canvas, px. */
constexpr int kXcBarogramW = 1400, kXcBarogramH = 600;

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
