// Layout of every plate in extreme cases: no two text boxes overlap, none leaves the canvas,
// every text colour reads at >= 4.5:1 (WCAG AA) on the plot panel; no piece of furniture
// (legend box or row, colour bar, scale bar, north and downhill arrows) leaves the canvas,
// touches another or lies under a text not its own; and the label placer itself keeps labels
// off each other, reserved boxes and the bounds. The cases are synthetic (made
// here, never by a solver): 30-gate and one-gate courses, and the committed demo flight scaled
// to 465 km and to 2 km, moved across the antimeridian and next to the pole, and given a very
// long pilot name. Every draw_text call is recorded (render::TextRecorder).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "model/ski_sweep.hpp"
#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/plate.hpp"
#include "render/ski_plates.hpp"
#include "render/ski_sweep_plate.hpp"
#include "render/xc_plates.hpp"
#include "report/report_input.hpp"

namespace fs = std::filesystem;
using namespace optiline;

namespace {

const fs::path kData = fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data";

/** A ski result with `gates` gates alternating right/left, 15 m apart, and a line through them
 *  (times from v = sqrt(2 g y sin 15°) less 10% per turn): layout input only, not physics. */
model::SkiResult synthetic_course(int gates, const std::string& name) {
  model::SkiResult r;
  r.version = "test";
  auto& c = r.course;
  c.name = name;
  c.slope_deg = 15;
  c.corridor_x_min = -12, c.corridor_x_max = 12;
  c.mu = 0.05, c.k = 0.003;
  const double spacing = 15;
  for (int i = 0; i < gates; ++i) {
    model::SkiGate g;
    g.y = spacing * (i + 1);
    g.x = i % 2 == 0 ? 3 : -3;
    g.pass = i % 2 == 0 ? model::SkiGatePass::kRight : model::SkiGatePass::kLeft;
    g.line_x_min = g.pass == model::SkiGatePass::kRight ? g.x : c.corridor_x_min;
    g.line_x_max = g.pass == model::SkiGatePass::kRight ? c.corridor_x_max : g.x;
    c.gates.push_back(g);
  }
  c.finish_y = spacing * (gates + 1);
  c.finish_x_min = -6, c.finish_x_max = 6;
  r.mesh.columns = 16;
  r.mesh.rows_between = 2;
  double t = 0, ne_t = 0, y_prev = 0, x_prev = 0;
  model::SkiNode start;
  r.line.push_back(start);
  r.no_elimination.line.push_back(start);
  r.mesh.row_list.push_back({model::SkiRowKind::kStart, -1, 0, 0, 0, 1});
  for (int i = 0; i <= gates; ++i) {
    const double y = spacing * (i + 1);
    const double x = i < gates ? c.gates[static_cast<std::size_t>(i)].x * 1.3 : 0;
    const double v = std::sqrt(2 * 9.81 * y * std::sin(15 * M_PI / 180));
    const double ds = std::hypot(y - y_prev, x - x_prev);
    t += ds / (0.9 * v);
    ne_t += ds / v;
    model::SkiNode n;
    n.x = x, n.y = y, n.t_s = t, n.v_in_mps = 0.95 * v, n.v_mps = 0.85 * v;
    r.line.push_back(n);
    model::SkiNode ne = n;
    ne.t_s = ne_t, ne.v_in_mps = v, ne.v_mps = v, ne.x = 0.6 * x;
    r.no_elimination.line.push_back(ne);
    if (i < gates) r.splits.push_back({i, t, n.v_mps});
    r.mesh.row_list.push_back({i < gates ? model::SkiRowKind::kGate : model::SkiRowKind::kFinish,
                               i < gates ? i : -1, y, -12, 12, 16});
    y_prev = y, x_prev = x;
  }
  r.mesh.rows = static_cast<int>(r.mesh.row_list.size());
  r.time_s = t;
  r.no_elimination.time_s = ne_t;
  for (int m : {8, 16, 32, 64}) {
    r.convergence.push_back({m, t * (1 + 0.4 / m), ne_t * (1 + 0.3 / m), 10.0, 1000 * m});
  }
  return r;
}

/** The committed demo flight scaled by `k` about its centre and moved to (lat, lon). */
model::XcScore moved_flight(double k, double lat1, double lon1, const std::string& pilot = "") {
  const auto entry = report::read_result((kData / "xc-sim-fai.json").string());
  model::XcScore s = std::get<model::XcScore>(entry.result);
  double lat0 = 0, lon0 = 0;
  for (std::size_t i = 0; i < s.track.lat.size(); ++i)
    lat0 += s.track.lat[i], lon0 += s.track.lon[i];
  lat0 /= static_cast<double>(s.track.lat.size());
  lon0 /= static_cast<double>(s.track.lat.size());
  const double c0 = std::cos(lat0 * M_PI / 180), c1 = std::cos(lat1 * M_PI / 180);
  auto move = [&](double& lat, double& lon, bool wrap) {
    const double x = (lon - lon0) * c0, y = lat - lat0;
    lat = lat1 + k * y;
    lon = lon1 + k * x / c1;
    if (wrap) lon = std::remainder(lon, 360.0);
  };
  for (std::size_t i = 0; i < s.track.lat.size(); ++i) move(s.track.lat[i], s.track.lon[i], true);
  auto move_solution = [&](model::XcSolution& sol) {
    for (auto* pts : {&sol.turnpoints, &sol.closing, &sol.endpoints}) {
      for (auto& p : *pts) move(p.lat, p.lon, true);
    }
    for (auto& l : sol.legs) l.km *= k;
    sol.distance_km *= k, sol.score *= k, sol.closing_km *= k, sol.closing_limit_km *= k;
  };
  move_solution(s.best);
  for (auto& sol : s.solutions) move_solution(sol);
  move(s.stats.takeoff.lat, s.stats.takeoff.lon, true);
  move(s.stats.landing.lat, s.stats.landing.lon, true);
  s.stats.track_length_km *= k;
  if (s.search) {
    // Boxes keep unwrapped longitudes (a box across 180° stays one box).
    for (auto& level : s.search->tree_levels) {
      for (auto& b : level) move(b.lat_min, b.lon_min, false), move(b.lat_max, b.lon_max, false);
    }
    for (auto& n : s.search->nodes) {
      for (auto& b : n.boxes) move(b.lat_min, b.lon_min, false), move(b.lat_max, b.lon_max, false);
    }
  }
  if (!pilot.empty()) s.pilot = pilot;
  return s;
}

/** Renders the plate while recording its text; returns the problems found (empty: clean). */
std::vector<std::string> layout_problems(const render::Plate& plate) {
  render::TextRecorder rec;
  const render::SurfacePtr surface = render::render_image(plate);
  // OPTILINE_LAYOUT_DUMP=DIR writes every plate rendered here, for looking at them.
  if (const char* dump = std::getenv("OPTILINE_LAYOUT_DUMP")) {
    cairo_surface_write_to_png(surface.get(), (fs::path(dump) / (plate.id + ".png")).c_str());
  }
  std::vector<std::string> problems;
  const auto& texts = rec.texts();
  const render::Box canvas{0, 0, static_cast<double>(plate.width_px),
                           static_cast<double>(plate.height_px)};
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const auto& a = texts[i];
    if (!canvas.contains(a.box)) {
      problems.push_back(plate.id + ": \"" + a.text + "\" leaves the canvas");
    }
    const double contrast = render::contrast_ratio(a.color, render::palette::kPanel);
    if (contrast < 4.5) {
      problems.push_back(plate.id + ": \"" + a.text + "\" contrast " +
                         std::to_string(contrast).substr(0, 4) + ":1 on the panel");
    }
    for (std::size_t j = i + 1; j < texts.size(); ++j) {
      // Ink boxes may touch (a descender over the next line's cap): more than half a pixel of
      // shared height and width is an overlap a reader sees.
      const auto& b = texts[j];
      const render::Box shrunk{b.box.x0 + 0.5, b.box.y0 + 0.5, b.box.x1 - 0.5, b.box.y1 - 0.5};
      if (a.box.overlaps(shrunk)) {
        problems.push_back(plate.id + ": \"" + a.text + "\" overlaps \"" + b.text + "\"");
      }
    }
  }
  // Furniture: inside the canvas, clear of other furniture (with a pixel between them: a scale
  // bar touching a legend box reads as part of it) and of every text not its own.
  const auto& furniture = rec.furniture();
  for (std::size_t i = 0; i < furniture.size(); ++i) {
    const auto& f = furniture[i];
    if (!canvas.contains(f.box))
      problems.push_back(plate.id + ": a " + f.what + " leaves the canvas");
    for (std::size_t j = i + 1; j < furniture.size(); ++j) {
      const auto& g = furniture[j].box;
      if (f.box.overlaps({g.x0 - 1, g.y0 - 1, g.x1 + 1, g.y1 + 1})) {
        problems.push_back(plate.id + ": a " + f.what + " touches a " + furniture[j].what);
      }
    }
    for (const auto& t : texts) {
      const render::Box shrunk{t.box.x0 + 0.5, t.box.y0 + 0.5, t.box.x1 - 0.5, t.box.y1 - 0.5};
      if (t.furniture != static_cast<int>(i) && f.box.overlaps(shrunk)) {
        problems.push_back(plate.id + ": \"" + t.text + "\" lies on a " + f.what);
      }
    }
  }
  if (texts.size() < 10)
    problems.push_back(plate.id + ": only " + std::to_string(texts.size()) + " texts recorded");
  return problems;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

void expect_clean_layout(const std::vector<render::Plate>& plates) {
  for (const auto& p : plates) {
    const auto problems = layout_problems(p);
    EXPECT_TRUE(problems.empty()) << problems.size() << " problem(s):" << joined(problems);
  }
}

TEST(LabelLayout, ThirtyGateCourse) {
  expect_clean_layout(render::ski_plates(synthetic_course(30, "Thirty gates"), "c30-"));
}

TEST(LabelLayout, OneGateCourse) {
  expect_clean_layout(render::ski_plates(synthetic_course(1, "One gate"), "c1-"));
}

TEST(LabelLayout, ThirtyGateCourseOnTerrain) {
  // The 30-gate course on a rolling, side-sloping hill (125 m of drop: contours every 10 m,
  // index labels in both strips among the gate labels). Break seen: the strips' label placer
  // not reserving the contour labels' boxes: "1500" under "G24  17.99 s".
  model::SkiResult r = synthetic_course(30, "Thirty gates on a hill");
  model::SkiTerrainGrid g;
  g.x0_m = r.course.corridor_x_min, g.y0_m = 0;
  g.cols = 25, g.rows = 200;
  g.dx_m = (r.course.corridor_x_max - r.course.corridor_x_min) / (g.cols - 1);
  g.dy_m = r.course.finish_y / (g.rows - 1);
  g.base_m = 1600;
  for (int row = 0; row < g.rows; ++row) {
    for (int c = 0; c < g.cols; ++c) {
      const double x = g.x0_m + c * g.dx_m, y = row * g.dy_m;
      g.z_m.push_back(-0.27 * y + 0.8 * std::sin(2 * M_PI * y / 40) + 0.1 * x);
    }
  }
  r.terrain = g;
  expect_clean_layout(render::ski_plates(r, "c30t-"));
}

TEST(LabelLayout, CommittedResults) {
  for (const char* name :
       {"ski-gs-unsymmetric", "ski-infeasible", "ski-runs", "ski-terrain-runs", "xc-sim-fai"}) {
    const auto e = report::read_result((kData / (std::string(name) + ".json")).string());
    if (const auto* ski = std::get_if<model::SkiResult>(&e.result)) {
      expect_clean_layout(render::ski_plates(*ski, std::string(name) + "-"));
    } else {
      expect_clean_layout(render::xc_plates(std::get<model::XcScore>(e.result), "xc-"));
    }
  }
}

TEST(LabelLayout, CommittedSweep) {
  const auto j = nlohmann::json::parse(core::read_file(kData / "sweep-gs-symmetric.json", 1 << 20));
  expect_clean_layout({render::ski_sweep_plate(j.get<model::SkiSweep>())});
}

/** The texts a plate draws, recorded. */
struct RecordedPlate {
  std::vector<render::TextRecord> texts;
  std::vector<render::FurnitureRecord> furniture;
};
RecordedPlate record(const render::Plate& plate) {
  render::TextRecorder rec;
  const render::SurfacePtr surface = render::render_image(plate);
  return {rec.texts(), rec.furniture()};
}

/** The colour bar of a plate: "colour bar LO to HI" ("" when it has none). */
std::string colour_bar(const RecordedPlate& p) {
  for (const auto& f : p.furniture) {
    if (f.what.rfind("colour bar", 0) == 0) return f.what;
  }
  return "";
}

TEST(LabelLayout, OneSpeedScaleAcrossTheCourseAndThe3dPlate) {
  // The 3-D plate's colour bar went to 90 km/h (a nice range in m/s) where the course plate's
  // went to 100 (in km/h) for the same result: one colour meant two speeds.
  for (const char* name : {"ski-gs-unsymmetric", "ski-runs"}) {
    const auto e = report::read_result((kData / (std::string(name) + ".json")).string());
    const auto plates = render::ski_plates(std::get<model::SkiResult>(e.result), "");
    std::string course, slope;
    for (const auto& p : plates) {
      if (p.id == "course") course = colour_bar(record(p));
      if (p.id == "slope-3d") slope = colour_bar(record(p));
    }
    EXPECT_NE(course, "") << name;
    EXPECT_EQ(course, slope) << name;
  }
}

TEST(LabelLayout, SkidsAreMarkersWithOneLegendEntry) {
  // "R 14 m skids" at every gate cluttered the course plate: now rings on the line and one
  // legend entry, and no radius label at any gate.
  const auto e = report::read_result((kData / "ski-gs-unsymmetric.json").string());
  const auto& r = std::get<model::SkiResult>(e.result);
  ASSERT_TRUE(std::any_of(r.carving.gates.begin(), r.carving.gates.end(),
                          [](const auto& g) { return !g.carvable; }));
  const auto course = record(render::ski_plates(r, "").front());
  int skids = 0;
  for (const auto& t : course.texts) {
    skids += t.text.find("skids") != std::string::npos ? 1 : 0;
    EXPECT_NE(t.text.rfind("R ", 0), 0u) << "a radius label: " << t.text;
  }
  EXPECT_EQ(skids, 1);
}

TEST(LabelLayout, FurnitureIsRecordedAndOverlapsAreFound) {
  // The check itself: a legend, a scale bar drawn onto it and a text on the bar are found.
  render::TextRecorder rec;
  render::SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 400, 300));
  render::ContextPtr cr(cairo_create(surface.get()));
  render::draw_legend(cr.get(), 20, 20,
                      {{"a line", render::palette::kInk, render::LegendMark::kLine, 2}});
  render::draw_scale_bar(cr.get(), 40, 40, 1, 100, "m");
  ASSERT_EQ(rec.furniture().size(), 2u);
  EXPECT_EQ(rec.furniture()[0].what, "legend");
  EXPECT_EQ(rec.furniture()[1].what, "scale bar");
  EXPECT_TRUE(rec.furniture()[0].box.overlaps(rec.furniture()[1].box));
  // Their own texts belong to them; a text drawn outside any furniture belongs to none.
  render::draw_text(cr.get(), 50, 36, "stray", {12, false, render::palette::kInk});
  ASSERT_EQ(rec.texts().size(), 4u);
  EXPECT_EQ(rec.texts()[0].furniture, 0);
  EXPECT_EQ(rec.texts()[1].furniture, 1);
  EXPECT_EQ(rec.texts()[3].furniture, -1);
}

TEST(LabelLayout, FlightOf465Km) {
  // The demo triangle is about 35 km: scaled 13.3 times it is a 465 km flight.
  expect_clean_layout(render::xc_plates(moved_flight(13.3, 46.0, 7.5), "f465-"));
}

TEST(LabelLayout, FlightOf2Km) {
  expect_clean_layout(render::xc_plates(moved_flight(2.0 / 35, 46.0, 7.5), "f2-"));
}

TEST(LabelLayout, FlightAcrossTheAntimeridian) {
  const auto s = moved_flight(1.0, -41.0, 180.0);
  bool east = false, west = false;
  for (double lon : s.track.lon) east |= lon > 179.9, west |= lon < -179.9;
  ASSERT_TRUE(east && west) << "the moved track must cross 180°";
  expect_clean_layout(render::xc_plates(s, "am-"));
}

TEST(LabelLayout, FlightNearThePole) {
  expect_clean_layout(render::xc_plates(moved_flight(1.0, 89.2, 20.0), "pole-"));
}

TEST(LabelLayout, LongPilotName) {
  const std::string pilot =
      "Maximiliane Alexandra Konstantinopoulou-Wolkenstein von und zu Hohenfels-Ebersberg "
      "(Fédération Aéronautique Internationale, very long club name)";
  expect_clean_layout(render::xc_plates(moved_flight(1.0, 46.0, 7.5, pilot), "long-"));
}

/** A small surface to drive the placer directly. */
struct Canvas {
  render::SurfacePtr surface{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 400, 300)};
  render::ContextPtr cr{cairo_create(surface.get())};
};

TEST(LabelPlacer, CrowdedLabelsNeverOverlapAndStayInside) {
  Canvas c;
  render::LabelPlacer p(c.cr.get(), {0, 0, 400, 300});
  p.reserve({150, 100, 250, 200});  // a legend in the middle
  // Twelve labels all anchored at nearly the same point, next to the legend and the edge.
  for (int i = 0; i < 12; ++i) {
    p.add("label " + std::to_string(i), {12, true, render::palette::kInk}, 140 + i, 95, 9);
  }
  p.draw();
  ASSERT_EQ(p.placed().size(), 12u);
  for (std::size_t i = 0; i < p.placed().size(); ++i) {
    const auto& a = p.placed()[i];
    EXPECT_TRUE(a.clean) << a.text;
    EXPECT_TRUE((render::Box{0, 0, 400, 300}).contains(a.box)) << a.text;
    EXPECT_FALSE(a.box.overlaps({150, 100, 250, 200})) << a.text << " covers the legend";
    for (std::size_t j = i + 1; j < p.placed().size(); ++j) {
      EXPECT_FALSE(a.box.overlaps(p.placed()[j].box)) << a.text << " / " << p.placed()[j].text;
    }
  }
  // The first label takes its preferred place; crowded ones moved out and got leaders.
  EXPECT_FALSE(p.placed()[0].leader);
  int leaders = 0;
  for (const auto& l : p.placed()) leaders += l.leader ? 1 : 0;
  EXPECT_GT(leaders, 3);
}

TEST(LabelPlacer, KeepsOffALineWhenThereIsRoom) {
  Canvas c;
  render::LabelPlacer p(c.cr.get(), {0, 0, 400, 300});
  // A horizontal line through the anchor, and one going up-right: east and north-east are
  // crossed, so the label must take another side.
  p.avoid_segment(0, 150, 400, 150);
  p.avoid_segment(200, 150, 400, 0);
  p.add("TP1 12:00", {12, true, render::palette::kInk}, 200, 150, 9, render::LabelPlacer::kEast);
  p.draw();
  const auto& b = p.placed()[0].box;
  EXPECT_TRUE(b.y1 < 150 || b.y0 > 150) << "the label sits on the horizontal line";
  EXPECT_FALSE(p.placed()[0].leader) << "room on the first ring";
}

TEST(LabelPlacer, AnOptionalLabelWithNoRoomIsLeftOut) {
  Canvas c;
  render::LabelPlacer p(c.cr.get(), {0, 0, 60, 20});
  p.add("G1", {10.5, true, render::palette::kInk}, 20, 19, 1, render::LabelPlacer::kNorth, true);
  p.add("G2", {10.5, true, render::palette::kInk}, 22, 19, 1, render::LabelPlacer::kNorth, true);
  p.add("G3", {10.5, true, render::palette::kInk}, 24, 19, 1, render::LabelPlacer::kNorth, true);
  p.draw();
  EXPECT_TRUE(p.placed()[0].drawn);
  int drawn = 0;
  for (const auto& l : p.placed()) drawn += l.drawn ? 1 : 0;
  EXPECT_LT(drawn, 3) << "three labels cannot share a 60 x 20 px band";
  for (std::size_t i = 0; i < p.placed().size(); ++i) {
    for (std::size_t j = i + 1; j < p.placed().size(); ++j) {
      if (p.placed()[i].drawn && p.placed()[j].drawn) {
        EXPECT_FALSE(p.placed()[i].box.overlaps(p.placed()[j].box));
      }
    }
  }
}

TEST(Contrast, WcagFormulaAndThePalette) {
  EXPECT_NEAR(render::contrast_ratio({0, 0, 0}, {1, 1, 1}), 21.0, 1e-9);
  EXPECT_NEAR(render::contrast_ratio({1, 1, 1}, {1, 1, 1}), 1.0, 1e-9);
  // #767676 on white is the well-known 4.54:1 AA threshold grey.
  EXPECT_NEAR(render::contrast_ratio({118 / 255.0, 118 / 255.0, 118 / 255.0}, {1, 1, 1}), 4.54,
              0.01);
  // The accent orange is a mark colour only: as text it fails, its text variant passes.
  EXPECT_LT(render::contrast_ratio(render::palette::kAccent, {1, 1, 1}), 3.0);
  EXPECT_GE(render::contrast_ratio(render::palette::kAccentText, render::palette::kPanel), 4.5);
  EXPECT_GE(render::contrast_ratio(render::palette::kGoodText, render::palette::kPanel), 4.5);
}

}  // namespace
