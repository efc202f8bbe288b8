// Ski courses on terrain (src/ski/README.md §Terrain): the oracles of issue 27. Every raster is
// written here with GDAL's API (tests/terrain/test_rasters.hpp): heights are a function of the
// cell centre's horizontal course coordinates, computed with GeographicLib's LocalCartesian
// independently of the engine's projection.
#include <gtest/gtest.h>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "coach/surface_check.hpp"
#include "ski/carving.hpp"
#include "ski/course.hpp"
#include "ski/dp.hpp"
#include "ski/dp_opencl.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski/segment_model.hpp"
#include "ski/surface.hpp"
#include "tests/cl/cl_test_support.hpp"
#include "tests/ski/ski_test_support.hpp"
#include "tests/terrain/test_rasters.hpp"

namespace optiline::ski {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;
constexpr double kLat0 = 46.0, kLon0 = 7.0;  // the courses' start
constexpr double kBearing = 200;             // the fall line's bearing, deg

using coach::check_run_altitudes;
using coach::median_altitude_offset_m;
using coach::RunFix;
using coach::RunTrack;
/** Height above the start of a point (x across, d down the fall line, horizontal metres). */
using HeightFn = std::function<double(double x_m, double d_m)>;

/** A folder for one test's files, removed afterwards. */
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("optiline_ski_terrain_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

/** Writes a WGS84 raster of ~1 m cells around the start covering x in [-60, 60], d in
 *  [-20, 260], heights 1500 + h(x, d); `nodata` cells (col, row) are no data. */
std::string write_hill(const fs::path& dir, const HeightFn& h,
                       const std::vector<std::pair<int, int>>& nodata = {}) {
  const GeographicLib::LocalCartesian enu(kLat0, kLon0, 0);
  const double sb = std::sin(kBearing * kDeg), cb = std::cos(kBearing * kDeg);
  terrain::testing::GridSpec g;
  const double dlat = 1 / 111132.0, dlon = 1 / (111320.0 * std::cos(kLat0 * kDeg));
  g.cell_x = dlon;
  g.cell_y = dlat;
  // The box in east/north holding the course box (bearing 200: the fall line runs SSW).
  g.west = kLon0 - 160 * dlon;
  g.north = kLat0 + 80 * dlat;
  g.cols = 320;
  g.rows = 360;
  g.epsg = 4326;
  if (!nodata.empty()) g.nodata = -9999;
  const std::string path = (dir / "hill.tif").string();
  terrain::testing::write_raster(
      path, "GTiff", g,
      [&](double lon, double lat) {
        double e = 0, n = 0, u = 0;
        enu.Forward(lat, lon, 0, e, n, u);
        return 1500 + h(e * cb - n * sb, e * sb + n * cb);
      },
      nodata);
  return path;
}

/** Writes a terrain course file beside the raster and loads it. */
Course terrain_course(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "course.json";
  std::ofstream(file) << "{\"format\": \"optiline-course/1\", \"terrain\": {\"file\": "
                         "\"hill.tif\"}, \"geo\": {\"lat\": "
                      << kLat0 << ", \"lon\": " << kLon0 << ", \"bearing_deg\": " << kBearing
                      << "}, " << body << "}";
  return load_course(file.string());
}

/** A number as JSON text, all digits. */
std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

SolveOptions serial(int columns, int rows_between) {
  return test::serial_options(columns, rows_between);
}

TEST(TerrainCourse, PlaneRasterEqualsThePlaneCourse) {
  // Break seen: the friction normal's z taken as 1 in surface_segment: 7.2870 s vs 7.2533 s.
  const TempDir dir("plane");
  const double alpha = 17, ca = std::cos(alpha * kDeg);
  write_hill(dir.path, [&](double, double d) { return -d * std::tan(alpha * kDeg); });
  // Plane course: y on the slope; the terrain course gives the same points horizontally.
  auto body = [&](double scale, const std::string& slope) {
    auto y = [&](double v) { return num(v * scale); };
    return slope +
           "\"corridor\": {\"x_min\": -15, \"x_max\": 15}, \"start\": {\"x\": 0, \"y\": 0}, " +
           "\"gates\": [{\"x\": 4, \"y\": " + y(18) +
           ", \"pass\": \"right\"}, {\"x\": -5, \"y\": " + y(37) +
           ", \"pass\": \"left\"}], \"finish\": {\"x_min\": -15, \"x_max\": 15, \"y\": " + y(55) +
           "}, \"skier\": {\"mu\": 0.05, \"k\": 0.002}, \"mesh\": {\"columns\": 9, " +
           "\"rows_between\": 2}";
  };
  const Course plane =
      test::course_from(body(1, "\"slope_deg\": 17, ") + ", \"turn\": {\"model\": \"carve\"}");
  const Course hill = terrain_course(dir.path, body(ca, ""));
  ASSERT_TRUE(hill.surface);
  EXPECT_NEAR(hill.slope_deg, alpha, 1e-6);
  const model::SkiResult a = solve_course(plane, serial(9, 2));
  const model::SkiResult b = solve_course(hill, serial(9, 2));
  ASSERT_TRUE(a.time_s && b.time_s);
  EXPECT_NEAR(*b.time_s / *a.time_s, 1, 1e-6) << *a.time_s << " vs " << *b.time_s;
  ASSERT_TRUE(a.no_elimination.time_s && b.no_elimination.time_s);
  EXPECT_NEAR(*b.no_elimination.time_s / *a.no_elimination.time_s, 1, 1e-6);
  // Exact mode on one mesh: the same optimum.
  DpOptions da = test::options_for(plane, false, true), db = test::options_for(hill, false, true);
  const DpSolution ea = solve_dp_serial(build_mesh(plane, 6, 1), da);
  const DpSolution eb = solve_dp_serial(build_mesh(hill, 6, 1), db);
  ASSERT_TRUE(ea.feasible && eb.feasible);
  EXPECT_NEAR(eb.time_s / ea.time_s, 1, 1e-9);
}

TEST(TerrainCourse, TwoPitchHillStraightDownHasItsClosedForm) {
  // Break seen: the segment length taken horizontally in surface_segment: 7.678 s vs 8.054 s.
  const TempDir dir("twopitch");
  const double t20 = std::tan(20 * kDeg), t10 = std::tan(10 * kDeg);
  write_hill(dir.path,
             [&](double, double d) { return d < 50 ? -t20 * d : -t20 * 50 - t10 * (d - 50); });
  const Course hill = terrain_course(
      dir.path,
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}, \"skier\": {\"mu\": 0, \"k\": 0}, "
      "\"mesh\": {\"columns\": 9, \"rows_between\": 3}");
  const double g = 9.81;
  const double l1 = 50 / std::cos(20 * kDeg), a1 = g * std::sin(20 * kDeg);
  const double l2 = 50 / std::cos(10 * kDeg), a2 = g * std::sin(10 * kDeg);
  const double t1 = std::sqrt(2 * l1 / a1), v1 = a1 * t1;
  const double t2 = (std::sqrt(v1 * v1 + 2 * a2 * l2) - v1) / a2;
  const double closed = t1 + t2;  // 7.1187 s
  // The straight line itself, timed by the engine's path simulation on 1 m rows.
  std::vector<double> x, y;
  for (int i = 0; i <= 100; ++i) {
    x.push_back(0);
    y.push_back(i);
  }
  DpOptions d = test::options_for(hill, true);
  const DpSolution straight = simulate_path(x, y, d);
  ASSERT_TRUE(straight.feasible);
  EXPECT_NEAR(straight.time_s / closed, 1, 1e-4) << straight.time_s << " vs " << closed;
  const model::SkiResult r = solve_course(hill, serial(9, 3));
  ASSERT_TRUE(r.time_s);
  EXPECT_GT(*r.time_s, closed * (1 - 1e-4));
  EXPECT_LT(*r.time_s, closed * 1.003) << *r.time_s << " vs " << closed;
}

/** The time straight down x = 0 through rows `y` (horizontal metres), each segment timed on
 *  its node-to-node chord alone: the model before sub-chords, computed here from the ground's
 *  points with surface_segment and simulate_closed (the figure the sub-chords must beat). */
double chord_only_time(const Course& c, const std::vector<double>& y) {
  double t = 0, v = 0;
  for (std::size_t r = 0; r + 1 < y.size(); ++r) {
    const SurfacePoint p0 = c.surface->at(0, y[r]), p1 = c.surface->at(0, y[r + 1]);
    const SurfaceSegment g = surface_segment(p0, p1, 0, y[r], 0, y[r + 1], 9.81, c.skier.mu);
    const SegmentResult s = simulate_closed(g.l_m, g.a_mps2, c.skier.k_per_m, v);
    if (!s.feasible) return NAN;
    t += s.t_s;
    v = s.v1_mps;
  }
  return t;
}

/** The path simulation's time straight down x = 0 through rows `y`. */
double straight_time(const Course& c, const std::vector<double>& y) {
  DpOptions d = test::options_for(c, true);
  const DpSolution s = simulate_path(std::vector<double>(y.size(), 0.0), y, d);
  return s.feasible ? s.time_s : NAN;
}

/** The two-pitch hill of TwoPitchHillStraightDownHasItsClosedForm and its closed form, s. */
std::string write_two_pitch(const fs::path& dir) {
  const double t20 = std::tan(20 * kDeg), t10 = std::tan(10 * kDeg);
  return write_hill(
      dir, [&](double, double d) { return d < 50 ? -t20 * d : -t20 * 50 - t10 * (d - 50); });
}
double two_pitch_closed_form() {
  const double g = 9.81;
  const double l1 = 50 / std::cos(20 * kDeg), a1 = g * std::sin(20 * kDeg);
  const double l2 = 50 / std::cos(10 * kDeg), a2 = g * std::sin(10 * kDeg);
  const double t1 = std::sqrt(2 * l1 / a1), v1 = a1 * t1;
  return t1 + (std::sqrt(v1 * v1 + 2 * a2 * l2) - v1) / a2;  // 8.0534 s
}

TEST(TerrainCourse, BreakOfSlopeBetweenRowsIsFollowedBySubChords) {
  // Break seen: kBendToleranceM = 1e9 (never split): 1.6e-3 off the closed form, as the chords.
  const TempDir dir("twopitchrows");
  write_two_pitch(dir.path);
  const Course hill = terrain_course(
      dir.path,
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}, \"skier\": {\"mu\": 0, \"k\": 0}");
  const double closed = two_pitch_closed_form();
  // Rows 25 m apart with the break 7.5 m below one of them: the chord over it cuts the corner.
  const std::vector<double> y = {0, 17.5, 42.5, 67.5, 92.5, 100};
  const double chords = chord_only_time(hill, y), sub = straight_time(hill, y);
  EXPECT_GT(std::abs(chords / closed - 1), 1e-3) << chords << " vs " << closed;
  EXPECT_NEAR(sub / closed, 1, 1e-3) << sub << " vs " << closed << " (chords " << chords << ")";
  // The DP on those rows (serial, exact mode) finds that straight line and its time.
  Mesh mesh = build_mesh(hill, 9, 4);
  ASSERT_EQ(mesh.row_count(), 6);
  for (int r = 0; r < 6; ++r)
    mesh.rows[static_cast<std::size_t>(r)].y_m = y[static_cast<std::size_t>(r)];
  for (const bool exact : {false, true}) {
    SCOPED_TRACE(exact);
    DpOptions o = test::options_for(hill, false, exact);
    const DpSolution s = solve_dp_serial(mesh, o);
    ASSERT_TRUE(s.feasible);
    EXPECT_NEAR(s.time_s / closed, 1, 1e-3);
    EXPECT_NEAR(s.time_s, sub, 1e-9);
  }
}

/** A 15 deg pitch with a knoll 2 m high (a roll-over, then a compression) centred 50 m down. */
double knoll(double, double d) {
  return -std::tan(15 * kDeg) * d + 2 * std::exp(-(d - 50) * (d - 50) / 64);
}
constexpr const char* kKnollCourse =
    "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
    "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}, \"skier\": {\"mu\": 0.05, "
    "\"k\": 0.002}";

TEST(TerrainCourse, KnollOnCoarseRowsMatchesFineRows) {
  // Break seen: kBendToleranceM = 1e9 (never split): the 20 m rows 5.9e-3 off the 0.5 m rows.
  const TempDir dir("knoll");
  write_hill(dir.path, knoll);
  const Course hill = terrain_course(dir.path, kKnollCourse);
  std::vector<double> fine, coarse;
  for (int i = 0; i <= 200; ++i) fine.push_back(0.5 * i);
  for (int i = 0; i <= 5; ++i) coarse.push_back(20.0 * i);
  // The reference: 0.5 m rows, whose chords lie within 2 mm of the ground (no sub-chords).
  const double reference = straight_time(hill, fine);
  EXPECT_NEAR(chord_only_time(hill, fine) / reference, 1, 1e-12);
  const double chords = chord_only_time(hill, coarse), sub = straight_time(hill, coarse);
  EXPECT_GT(std::abs(chords / reference - 1), 2e-3) << chords << " vs " << reference;
  EXPECT_NEAR(sub / reference, 1, 1e-3)
      << sub << " vs " << reference << " (chords " << chords << ")";
  // The DP on the coarse rows: the straight line, timed as the path simulation times it.
  const Mesh mesh = build_mesh(hill, 9, 4);
  ASSERT_EQ(mesh.rows[1].y_m, 20);
  DpOptions o = test::options_for(hill);
  const DpSolution s = solve_dp_serial(mesh, o);
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.time_s / reference, 1, 1e-3);
  EXPECT_LE(s.time_s, sub + 1e-9);
}

TEST(TerrainCourse, SubChordsAgreeSerialAndOpenClOnTheKnoll) {
  // Break seen: the kernel without its sub-chord loop (any_split = 0): 0.06 s off the serial time.
  OPTILINE_REQUIRE_OPENCL(rt);
  const TempDir dir("knollcl");
  write_hill(dir.path, knoll);
  const Course hill = terrain_course(dir.path, kKnollCourse);
  const Mesh mesh = build_mesh(hill, 9, 4);
  for (const bool no_elimination : {false, true}) {
    SCOPED_TRACE(no_elimination);
    DpOptions o = test::options_for(hill, no_elimination);
    const DpSolution serial = solve_dp_serial(mesh, o);
    ASSERT_TRUE(serial.feasible);
    // The device's own vector width and one edge per work item (a GPU's: scalar selects).
    for (const int vw : {0, 1}) {
      SCOPED_TRACE(vw);
      model::BackendInfo info;
      OpenClOptions co;
      co.vector_width = vw;
      const DpSolution device = solve_dp_opencl(mesh, o, co, info);
      EXPECT_EQ(info.used, model::Backend::kOpenCl);
      ASSERT_TRUE(device.feasible);
      EXPECT_EQ(device.nodes, serial.nodes);
      EXPECT_NEAR(device.time_s, serial.time_s, 1e-9);
    }
    // The float kernel: its line re-timed in double, within its documented few 1e-6.
    model::BackendInfo info;
    OpenClOptions co;
    co.precision = model::KernelPrecision::kFloat;
    const DpSolution device = solve_dp_opencl(mesh, o, co, info);
    ASSERT_TRUE(device.feasible);
    EXPECT_NEAR(device.time_s / serial.time_s, 1, 1e-5);
  }
}

TEST(TerrainCourse, SideHillDriftsLikeARotatedPlane) {
  // Break seen: the raster sampled at -x (a mirrored side hill) drifts the wrong way (max x 0).
  const TempDir dir("sidehill");
  const double alpha = 20, theta = 25;
  const double ta = std::tan(alpha * kDeg), st = std::sin(theta * kDeg),
               ct = std::cos(theta * kDeg);
  write_hill(dir.path, [&](double x, double d) { return -ta * (x * st + d * ct); });
  const Course hill = terrain_course(
      dir.path,
      "\"corridor\": {\"x_min\": -40, \"x_max\": 40}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": 0, \"x_max\": 0, \"y\": 60}, \"skier\": {\"mu\": 0, \"k\": 0}");
  // The same problem on the plane rotated to its fall line: the cycloid to the finish point.
  const double across = 0 * ct - 60 * st, down = 0 * st + 60 * ct;
  const double cycloid = test::cycloid_time(std::abs(across), down / std::cos(alpha * kDeg), alpha);
  SolveOptions o = serial(33, 7);
  o.no_elimination = true;
  const model::SkiResult r = solve_course(hill, o);
  ASSERT_TRUE(r.time_s);
  EXPECT_GT(*r.time_s, cycloid * (1 - 1e-6));
  EXPECT_LT(*r.time_s, cycloid * 1.003) << *r.time_s << " vs " << cycloid;
  // It drifts toward the fall line (+x) first, by the cycloid's bulge.
  double max_x = 0;
  for (const auto& p : r.line) max_x = std::max(max_x, p.x);
  EXPECT_GT(max_x, 3.0);
}

/** A weaving line through every row of `mesh`: x = 5 sin(2 pi s / 40) of s = y / y_scale (the
 *  slope distance on a plane course when y_scale is cos alpha), arriving at 15 m/s. */
std::vector<model::SkiNode> weave(const Mesh& mesh, double y_scale) {
  std::vector<model::SkiNode> line;
  for (const MeshRow& row : mesh.rows) {
    model::SkiNode n;
    n.y = row.y_m;
    n.x = 5 * std::sin(2 * M_PI * (row.y_m / y_scale) / 40);
    n.v_in_mps = 15;
    line.push_back(n);
  }
  return line;
}

/** The gates' courses of the carving checks: gates at s = 18 and 37 down the slope (y_scale as
 *  in weave), the finish at 55. */
std::string carving_course(double y_scale, const std::string& slope) {
  auto y = [&](double v) { return num(v * y_scale); };
  return slope +
         "\"corridor\": {\"x_min\": -15, \"x_max\": 15}, \"start\": {\"x\": 0, \"y\": 0}, " +
         "\"gates\": [{\"x\": 4, \"y\": " + y(18) +
         ", \"pass\": \"right\"}, {\"x\": -5, \"y\": " + y(37) +
         ", \"pass\": \"left\"}], \"finish\": {\"x_min\": -15, \"x_max\": 15, \"y\": " + y(55) +
         "}, \"skier\": {\"mu\": 0.05, \"k\": 0.002}, \"turn\": {\"model\": \"carve\"}";
}

TEST(TerrainCourse, CarvingCheckOnAPlaneRasterIsThePlaneCourses) {
  // Break seen: the horizontal turn on terrain (node_curvature, the carve branch): 8.16 m vs
  // the plane's 8.88 m, skid 1.16 vs 0.85 m/s, and the whole solve 8.5% off.
  const TempDir dir("carveplane");
  const double alpha = 17, ca = std::cos(alpha * kDeg);
  write_hill(dir.path, [&](double, double d) { return -d * std::tan(alpha * kDeg); });
  const Course plane = test::course_from(carving_course(1, "\"slope_deg\": 17, "));
  const Course hill = terrain_course(dir.path, carving_course(ca, ""));
  const Mesh pm = build_mesh(plane, 9, 4), hm = build_mesh(hill, 9, 4);
  const std::vector<model::SkiNode> pl = weave(pm, 1), hl = weave(hm, ca);
  const CarveRule rule = CarveRule::make(plane.turn, plane.skier.mu, plane.skier.g_mps2, alpha);
  const CarvingGround ground{hill.surface.get(), hill.skier.g_mps2};
  for (const bool carve : {false, true}) {
    SCOPED_TRACE(carve);
    const model::SkiCarving a =
        carve ? check_carving(pm, pl, rule, 15, 0.95) : check_carving(pm, pl);
    const model::SkiCarving b =
        carve ? check_carving(hm, hl, rule, 15, 0.95, ground) : check_carving(hm, hl, 15, ground);
    ASSERT_EQ(a.gates.size(), 2u);
    ASSERT_EQ(b.gates.size(), 2u);
    for (std::size_t g = 0; g < 2; ++g) {
      ASSERT_TRUE(a.gates[g].radius_m && b.gates[g].radius_m);
      EXPECT_NEAR(*b.gates[g].radius_m / *a.gates[g].radius_m, 1, 1e-6)
          << *a.gates[g].radius_m << " vs " << *b.gates[g].radius_m;
      EXPECT_NEAR(b.gates[g].y_m, a.gates[g].y_m * ca, 1e-6);
      EXPECT_EQ(b.gates[g].carvable, a.gates[g].carvable);
      EXPECT_EQ(b.gates[g].skid_loss_mps.has_value(), a.gates[g].skid_loss_mps.has_value());
      if (a.gates[g].skid_loss_mps && b.gates[g].skid_loss_mps) {
        EXPECT_NEAR(*b.gates[g].skid_loss_mps, *a.gates[g].skid_loss_mps, 1e-6);
      }
      ASSERT_EQ(b.gates[g].carve_limit_m.has_value(), a.gates[g].carve_limit_m.has_value());
      if (a.gates[g].carve_limit_m) {
        EXPECT_NEAR(*b.gates[g].carve_limit_m / *a.gates[g].carve_limit_m, 1, 1e-6);
      }
    }
  }
  // The whole solve: the answer's check on the plane raster is the plane course's.
  const model::SkiResult ra = solve_course(plane, serial(9, 2));
  const model::SkiResult rb = solve_course(hill, serial(9, 2));
  ASSERT_EQ(ra.carving.gates.size(), rb.carving.gates.size());
  for (std::size_t g = 0; g < ra.carving.gates.size(); ++g) {
    ASSERT_TRUE(ra.carving.gates[g].radius_m && rb.carving.gates[g].radius_m);
    EXPECT_NEAR(*rb.carving.gates[g].radius_m / *ra.carving.gates[g].radius_m, 1, 1e-4);
    EXPECT_EQ(rb.carving.gates[g].carvable, ra.carving.gates[g].carvable);
  }
}

TEST(TerrainCourse, CarvingCheckMeasuresTurnsInTheSideHillsTangentPlane) {
  // Break seen: node_curvature with the horizontal Menger curvature on terrain: ratio 0.926.
  const TempDir dir("carveside");
  const double alpha = 20, theta = 25;
  const double ta = std::tan(alpha * kDeg), st = std::sin(theta * kDeg),
               ct = std::cos(theta * kDeg);
  auto h = [&](double x, double d) { return -ta * (x * st + d * ct); };
  write_hill(dir.path, h);
  const Course hill = terrain_course(dir.path, carving_course(1, ""));
  const Mesh mesh = build_mesh(hill, 9, 4);
  const std::vector<model::SkiNode> line = weave(mesh, 1);
  const model::SkiCarving k = check_carving(mesh, line, 15, {hill.surface.get(), 9.81});
  // Independently: the circle through the three 3-D points (heights from h), projected along
  // the ground's normal into the tangent plane at the middle one.
  const double nn = std::sqrt(1 + ta * ta);
  const double n[3] = {ta * st / nn, ta * ct / nn, 1 / nn};
  auto radius_at = [&](std::size_t r) {
    double p[3][3];
    for (int q = 0; q < 3; ++q) {
      const model::SkiNode& v = line[r - 1 + static_cast<std::size_t>(q)];
      p[q][0] = v.x;
      p[q][1] = v.y;
      p[q][2] = h(v.x, v.y);
    }
    for (int q : {0, 2}) {
      double off = 0;
      for (int c = 0; c < 3; ++c) off += (p[q][c] - p[1][c]) * n[c];
      for (int c = 0; c < 3; ++c) p[q][c] -= off * n[c];
    }
    double ab[3], bc[3], ca[3];
    for (int c = 0; c < 3; ++c) {
      ab[c] = p[1][c] - p[0][c];
      bc[c] = p[2][c] - p[1][c];
      ca[c] = p[0][c] - p[2][c];
    }
    const double cr[3] = {ab[1] * bc[2] - ab[2] * bc[1], ab[2] * bc[0] - ab[0] * bc[2],
                          ab[0] * bc[1] - ab[1] * bc[0]};
    auto norm = [](const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
    return norm(ab) * norm(bc) * norm(ca) / (2 * norm(cr));
  };
  // Each gate's reach: halfway to the neighbouring key rows (start, gates, finish).
  std::vector<double> key;
  for (const MeshRow& row : mesh.rows)
    if (row.kind != RowKind::kBetween) key.push_back(row.y_m);
  ASSERT_EQ(k.gates.size(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const double lo = 0.5 * (key[g] + key[g + 1]), hi = 0.5 * (key[g + 1] + key[g + 2]);
    double tightest = INFINITY, flat = INFINITY;
    for (std::size_t r = 1; r + 1 < line.size(); ++r) {
      if (line[r].y < lo || line[r].y > hi) continue;
      tightest = std::min(tightest, radius_at(r));
      flat = std::min(flat, 1 / menger_curvature(line[r - 1].x, line[r - 1].y, line[r].x, line[r].y,
                                                 line[r + 1].x, line[r + 1].y));
    }
    ASSERT_TRUE(k.gates[g].radius_m);
    EXPECT_NEAR(*k.gates[g].radius_m / tightest, 1, 1e-6)
        << *k.gates[g].radius_m << " vs " << tightest << " (horizontal " << flat << ")";
    EXPECT_GT(std::abs(flat / tightest - 1), 0.01);  // the oracle tells the two apart
  }
}

TEST(TerrainCourse, BadTerrainCoursesNameTheFileAndWhatIsWrong) {
  // Break seen: without the slope_deg check in place_on_terrain the first case passes.
  const TempDir dir("errors");
  write_hill(dir.path, [](double, double d) { return -0.3 * d; }, {{142, 127}});
  const std::string ok =
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}";
  test::expect_error([&] { terrain_course(dir.path, "\"slope_deg\": 15, " + ok); },
                     "leave slope_deg out");
  test::expect_error(
      [&] {
        terrain_course(dir.path,
                       "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, "
                       "\"y\": 0}, \"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 900}");
      },
      "the finish");
  test::expect_error(
      [&] {
        terrain_course(dir.path,
                       "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, "
                       "\"y\": 0}, \"gates\": [{\"x\": 0, \"y\": 50, \"pass\": \"right\"}], "
                       "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}");
      },
      "no-data cell");
  std::ofstream(dir.path / "nogeo.json")
      << "{\"format\": \"optiline-course/1\", \"terrain\": {\"file\": \"hill.tif\"}, " << ok << "}";
  test::expect_error([&] { load_course((dir.path / "nogeo.json").string()); }, "needs \"geo\"");
  std::ofstream(dir.path / "band.json")
      << "{\"format\": \"optiline-course/1\", \"terrain\": {\"file\": \"hill.tif\", \"band\": 2}, "
         "\"geo\": {\"lat\": 46, \"lon\": 7, \"bearing_deg\": 200}, "
      << ok << "}";
  test::expect_error([&] { load_course((dir.path / "band.json").string()); }, "no band 2");
}

TEST(TerrainCourse, GatesByLatLonLandWhereTheFrameSays) {
  // Break seen: x and y swapped in terrain_point put the gate at x = 30, outside the corridor.
  const TempDir dir("latlon");
  write_hill(dir.path, [](double, double d) { return -0.3 * d; });
  const GeographicLib::LocalCartesian enu(kLat0, kLon0, 0);
  const double sb = std::sin(kBearing * kDeg), cb = std::cos(kBearing * kDeg);
  // The point x = 3, d = 30: e = x cb + d sb, n = d cb - x sb.
  double lat = 0, lon = 0, h = 0;
  enu.Reverse(3 * cb + 30 * sb, 30 * cb - 3 * sb, 0, lat, lon, h);
  const Course c = terrain_course(
      dir.path,
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"gates\": [{\"lat\": " +
          num(lat) + ", \"lon\": " + num(lon) +
          ", \"pass\": \"left\"}], \"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": "
          "100}");
  ASSERT_EQ(c.gates.size(), 1u);
  EXPECT_NEAR(c.gates[0].x_m, 3, 1e-3);
  EXPECT_NEAR(c.gates[0].y_m, 30, 1e-3);
}

TEST(TerrainCourse, SerialAndOpenClAgreeOnARollingRaster) {
  // Break seen: the kernel's carve load with carve_g_cos (the plane's) instead of g nz at the
  // node: the carve model's time 1.8e-3 s off the serial one.
  OPTILINE_REQUIRE_OPENCL(rt);
  const TempDir dir("rolling");
  write_hill(dir.path, [](double x, double d) {
    return -0.3 * d - 1.5 * std::cos(2 * M_PI * d / 35) + 0.06 * x + 0.8 * std::sin(x / 6 + d / 20);
  });
  const Course hill = terrain_course(
      dir.path,
      "\"corridor\": {\"x_min\": -15, \"x_max\": 15}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"gates\": [{\"x\": 4, \"y\": 25, \"pass\": \"right\"}, {\"x\": -4, \"y\": 50, "
      "\"pass\": \"left\"}, {\"x\": 3, \"y\": 75, \"pass\": \"right\"}], \"finish\": "
      "{\"x_min\": -15, \"x_max\": 15, \"y\": 100}, \"skier\": {\"mu\": 0.05, \"k\": 0.002}");
  const Mesh mesh = build_mesh(hill, 12, 3);
  for (const TurnModelKind kind :
       {TurnModelKind::kCarve, TurnModelKind::kRadius, TurnModelKind::kPenalty}) {
    for (const bool no_elimination : {false, true}) {
      SCOPED_TRACE(static_cast<int>(kind) * 2 + (no_elimination ? 1 : 0));
      DpOptions o = test::options_for(hill, no_elimination);
      o.turn = TurnModel::defaults(kind);
      if (kind == TurnModelKind::kRadius) o.turn.skid_lateral_g = 0.5;
      const DpSolution serial = solve_dp_serial(mesh, o);
      model::BackendInfo info;
      const DpSolution device = solve_dp_opencl(mesh, o, {}, info);
      EXPECT_EQ(info.used, model::Backend::kOpenCl);
      ASSERT_TRUE(serial.feasible && device.feasible);
      EXPECT_EQ(device.nodes, serial.nodes);
      EXPECT_NEAR(device.time_s, serial.time_s, 1e-9);
    }
  }
  // The whole solve (refinement, polish) on the OpenCL backend: the same answer.
  SolveOptions so = serial(12, 3);
  const model::SkiResult a = solve_course(hill, so);
  so.backend = model::Backend::kOpenCl;
  const model::SkiResult b = solve_course(hill, so);
  EXPECT_EQ(b.backend.used, model::Backend::kOpenCl);
  ASSERT_TRUE(a.time_s && b.time_s);
  EXPECT_NEAR(*b.time_s, *a.time_s, 1e-9);
}

/** A run of fixes down x = 2 every 5 m at `offset` m above `ground` (-2, 0, +2 m in turn). */
RunTrack run_above(const std::function<double(double)>& ground, double offset) {
  RunTrack run;
  run.source = "run.gpx";
  for (int i = 0; i <= 20; ++i) {
    RunFix f;
    f.x_m = 2;
    f.y_m = 5 * i;
    f.alt_m = ground(f.y_m) + offset + 2.0 * (i % 3 - 1);  // median: the offset
    run.fixes.push_back(f);
  }
  return run;
}

TEST(TerrainCourse, RunAltitudesAgainstTheGroundWarnBeyond30m) {
  // Break seen: the terrain's base height left out of ground_height_m: every offset is 1500 m.
  const TempDir dir("altitude");
  const double t20 = std::tan(20 * kDeg), t10 = std::tan(10 * kDeg);
  auto h = [&](double d) { return d < 50 ? -t20 * d : -t20 * 50 - t10 * (d - 50); };
  write_hill(dir.path, [&](double, double d) { return h(d); });
  const Course hill = terrain_course(
      dir.path,
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}");
  auto terrain_ground = [&](double y) { return 1500 + h(y); };
  const auto zero = median_altitude_offset_m(hill, run_above(terrain_ground, 0));
  ASSERT_TRUE(zero);
  EXPECT_NEAR(*zero, 0, 0.05);  // bilinear across the break in grade: centimetres
  EXPECT_EQ(check_run_altitudes(hill, run_above(terrain_ground, 29)), "");
  EXPECT_NE(check_run_altitudes(hill, run_above(terrain_ground, 31)).find("+31 m"),
            std::string::npos);
  EXPECT_NE(check_run_altitudes(hill, run_above(terrain_ground, -31)).find("-31 m"),
            std::string::npos);
  // A plane course placed with an altitude: the same check against its plane (issue 26).
  const Course plane = test::course_from(
      "\"slope_deg\": 17, \"geo\": {\"lat\": 46, \"lon\": 7, \"alt\": 1000, \"bearing_deg\": 0}, "
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}");
  auto plane_ground = [&](double y) { return 1000 - y * std::sin(17 * kDeg); };
  EXPECT_EQ(check_run_altitudes(plane, run_above(plane_ground, 29)), "");
  EXPECT_NE(check_run_altitudes(plane, run_above(plane_ground, 31)), "");
  EXPECT_NE(check_run_altitudes(plane, run_above(plane_ground, -600)).find("-600 m"),
            std::string::npos);
  // Without an altitude the plane has no datum: nothing to compare.
  const Course unplaced = test::course_from(
      "\"slope_deg\": 17, \"geo\": {\"lat\": 46, \"lon\": 7, \"bearing_deg\": 0}, "
      "\"corridor\": {\"x_min\": -10, \"x_max\": 10}, \"start\": {\"x\": 0, \"y\": 0}, "
      "\"finish\": {\"x_min\": -10, \"x_max\": 10, \"y\": 100}");
  EXPECT_FALSE(median_altitude_offset_m(unplaced, run_above(plane_ground, 600)));
}

}  // namespace
}  // namespace optiline::ski
