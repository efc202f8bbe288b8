#include "render/xc_plates.hpp"

#include <memory>

#include "model/xc_traits.hpp"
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

const XcSolution* best_triangle(const XcScore& s, bool fai) {
  const XcSolution* best = nullptr;
  for (const auto& sol : s.solutions) {
    if (!sol.found || !is_triangle(sol) || model::is_fai_triangle(s, sol) != fai) continue;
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
                        percent_label(model::fai_min_leg_percent(s)) + " FAI condition.",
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
