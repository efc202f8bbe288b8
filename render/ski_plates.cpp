#include "render/ski_plates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/gl/slope_scene.hpp"
#include "render/run_plates.hpp"
#include "render/ski_plate_parts.hpp"

namespace optiline::render {

using model::SkiNode;
using model::SkiResult;
using ski_parts::draw_ski_convergence;
using ski_parts::draw_ski_course;
using ski_parts::draw_ski_speed;
using ski_parts::kKmhPerMps;
using ski_parts::kSkiConvergenceH;
using ski_parts::kSkiConvergenceW;
using ski_parts::kSkiCourseH;
using ski_parts::kSkiCourseW;
using ski_parts::kSkiSpeedH;
using ski_parts::kSkiSpeedW;

Rgb pole_color(model::SkiGatePass pass) {
  switch (pass) {
    case model::SkiGatePass::kLeft:
      return palette::kLeftPole;
    case model::SkiGatePass::kRight:
      return palette::kRightPole;
    case model::SkiGatePass::kThrough:
      break;
  }
  return palette::kInk;
}

const SkiNode* node_at_y(const std::vector<SkiNode>& line, double y) {
  const SkiNode* best = nullptr;
  for (const auto& n : line) {
    if (!best || std::abs(n.y - y) < std::abs(best->y - y)) best = &n;
  }
  return best;
}

double arrival_speed(const model::SkiNode& n) { return n.v_in_mps > 0 ? n.v_in_mps : n.v_mps; }

SpeedScale speed_scale(const SkiResult& r) {
  SpeedScale s{0, 0};
  for (const auto* line : {&r.line, &r.no_elimination.line}) {
    for (const auto& n : *line) s.hi_kmh = std::max({s.hi_kmh, n.v_mps, arrival_speed(n)});
  }
  s.hi_kmh *= kKmhPerMps;
  if (!(s.hi_kmh > 0)) s.hi_kmh = 10;  // no line at all: a plain 0-10 km/h scale, never -1..1
  nice_range(s.lo_kmh, s.hi_kmh, 5);
  return s;
}

std::vector<Plate> ski_plates(const SkiResult& r, const std::string& prefix) {
  auto shared = std::make_shared<const SkiResult>(r);
  std::vector<Plate> plates;
  plates.push_back(
      {prefix + "course", "Course and mesh",
       "Top view at true scale: corridor, poles and gate lines, every mesh node, the "
       "optimal line and the ideal line ignoring turn losses (a lower bound, not skiable), both "
       "coloured by speed.",
       kSkiCourseW, kSkiCourseH,
       [shared](cairo_t* cr) { draw_ski_course(cr, *shared, kSkiCourseW, kSkiCourseH); }});
  plates.push_back(
      {prefix + "speed", "Speed and elapsed time",
       "Speed and elapsed time along the fall line for both lines, with gate splits.", kSkiSpeedW,
       kSkiSpeedH, [shared](cairo_t* cr) { draw_ski_speed(cr, *shared, kSkiSpeedW, kSkiSpeedH); }});
  if (!r.convergence.empty()) {
    plates.push_back({prefix + "convergence", "Mesh convergence",
                      "Final time against the number of mesh columns.", kSkiConvergenceW,
                      kSkiConvergenceH, [shared](cairo_t* cr) {
                        draw_ski_convergence(cr, *shared, kSkiConvergenceW, kSkiConvergenceH);
                      }});
  }
  for (auto& p : run_plates(shared, prefix)) plates.push_back(std::move(p));
  plates.push_back(slope_3d_plate(shared, prefix + "slope-3d"));
  return plates;
}

}  // namespace optiline::render
