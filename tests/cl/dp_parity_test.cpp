// OpenCL DP parity with the serial DP (dp.hpp): the same line (same nodes), the same number of
// simulations and time_s within 1e-9 relative, on the embedded examples and on seeded random
// courses; plus the staged back-pointer path, the too-big refusal and what BackendInfo records.
// Seed: OPTILINE_SEED overrides the fixed default (tests/test_seed.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "cl_test_support.hpp"
#include "core/errors.hpp"
#include "ski/course.hpp"
#include "ski/dp.hpp"
#include "ski/dp_opencl.hpp"
#include "ski/mesh.hpp"
#include "ski/optimizer.hpp"
#include "ski/turn_model.hpp"
#include "test_seed.hpp"

namespace optiline::ski {
namespace {

DpOptions options_for(const Course& c, bool no_elimination) {
  DpOptions o;
  o.slope_deg = c.slope_deg;
  o.skier = c.skier;
  o.penalty = c.penalty;
  o.turn = c.turn;
  o.no_elimination = no_elimination;
  return o;
}

void expect_parity(const Mesh& mesh, const DpOptions& o, const std::string& what,
                   const OpenClOptions& clo = {}) {
  SCOPED_TRACE(what);
  const DpSolution serial = solve_dp_serial(mesh, o);
  model::BackendInfo info;
  const DpSolution device = solve_dp_opencl(mesh, o, clo, info);
  EXPECT_EQ(info.used, model::Backend::kOpenCl);
  ASSERT_EQ(device.feasible, serial.feasible);
  EXPECT_EQ(device.simulations, serial.simulations);
  if (!serial.feasible) return;
  EXPECT_EQ(device.nodes, serial.nodes);
  // time_s is the device's own DP value (the per-node t_s and v_in are the host's re-simulation
  // of the chosen line, so comparing those would compare the host with itself): it equals the
  // serial DP's and the host's timing of the device's line to the last bits (only the math
  // library's exp/atanh may differ).
  EXPECT_NEAR(device.time_s, serial.time_s, 1e-12 * serial.time_s);
  const DpSolution host = simulate_line(mesh, o, device.nodes);
  ASSERT_TRUE(host.feasible);
  EXPECT_NEAR(device.time_s, host.time_s, 1e-12 * host.time_s);
}

nlohmann::json random_course(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  nlohmann::json c;
  c["format"] = "optiline-course/1";
  c["name"] = "random";
  c["slope_deg"] = 8 + 25 * u(rng);
  c["corridor"] = {{"x_min", -15}, {"x_max", 15}};
  c["start"] = {{"x", -5 + 10 * u(rng)}, {"y", 0}};
  const int n_gates = static_cast<int>(u(rng) * 4);
  double y = 0;
  nlohmann::json gates = nlohmann::json::array();
  for (int g = 0; g < n_gates; ++g) {
    y += 8 + 12 * u(rng);
    nlohmann::json gate = {{"x", -8 + 16 * u(rng)}, {"y", y}};
    const double p = u(rng);
    gate["pass"] = p < 0.1 ? "through" : (p < 0.55 ? "left" : "right");
    if (gate["pass"] != "through" && u(rng) < 0.5) {
      const double x = gate["x"].get<double>();
      const double room = gate["pass"] == "left" ? x + 15 : 15 - x;  // to the corridor edge
      gate["width"] = std::min(3 + 6 * u(rng), room - 0.5);
    }
    gates.push_back(gate);
  }
  c["gates"] = gates;
  const double fx = -4 + 8 * u(rng);
  const double fw = u(rng) < 0.2 ? 0 : 2 + 6 * u(rng);
  c["finish"] = {{"x_min", fx - fw / 2}, {"x_max", fx + fw / 2}, {"y", y + 8 + 12 * u(rng)}};
  const bool friction = u(rng) < 0.6;
  c["skier"] = {{"mu", friction ? 0.15 * u(rng) : 0.0},
                {"k", friction && u(rng) < 0.7 ? 0.06 * u(rng) : 0.0},
                {"carry", 0.85 + 0.15 * u(rng)}};
  const double pw = u(rng);
  c["penalty"] = {{"upper", 0.94 + 0.05 * u(rng)},
                  {"lower", 0.2 + 0.4 * u(rng)},
                  {"power", pw < 0.5 ? 4.0 : (pw < 0.75 ? 2.0 : 1.5 + 3 * u(rng))}};
  c["mesh"] = {{"columns", 2 + static_cast<int>(u(rng) * 19)},
               {"rows_between", static_cast<int>(u(rng) * 4)}};
  return c;
}

TEST(DpParity, SeededRandomCourses) {
  OPTILINE_REQUIRE_OPENCL(rt);
  std::mt19937_64 rng(optiline::test::test_seed());
  for (int n = 0; n < 60; ++n) {
    const auto json = random_course(rng);
    const Course c = parse_course(json.dump(), "random-" + std::to_string(n));
    const Mesh mesh = build_mesh(c, c.columns, c.rows_between);
    // Every fourth course also with the scalar kernel (VW = 1, the shape used on GPUs).
    OpenClOptions clo;
    clo.vector_width = n % 4 == 0 ? 1 : 0;
    for (bool ne : {false, true})
      expect_parity(mesh, options_for(c, ne),
                    "random course " + std::to_string(n) + (ne ? " no-elim" : "") + " VW " +
                        std::to_string(clo.vector_width) + ": " + json.dump(),
                    clo);
  }
}

TEST(DpParity, EmbeddedExamples) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const auto names = embedded_course_names();
  ASSERT_FALSE(names.empty()) << "no embedded example courses in this build";
  for (const auto& name : names) {
    const Course c = load_course("embedded:" + name);
    // Capped at 32 columns to keep the serial side quick (and under the sanitizers).
    const int columns = std::min(c.columns, 32);
    const Mesh mesh = build_mesh(c, columns, c.rows_between);
    for (bool ne : {false, true})
      expect_parity(mesh, options_for(c, ne), name + (ne ? " no-elim" : ""));
  }
}

TEST(DpParity, RadiusTurnModelOnSeededRandomCourses) {
  OPTILINE_REQUIRE_OPENCL(rt);
  std::mt19937_64 rng(optiline::test::test_seed() + 1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 40; ++n) {
    auto json = random_course(rng);
    json["turn"] = {{"model", "radius"}, {"min_radius_m", 3 + 20 * u(rng)}};
    if (n % 3 >= 1) json["turn"]["max_lateral_g"] = 0.3 + 2 * u(rng);
    if (n % 3 == 2) json["turn"]["skid_lateral_g"] = 0.1 + 0.5 * u(rng);
    const Course c = parse_course(json.dump(), "radius-" + std::to_string(n));
    OpenClOptions clo;
    clo.vector_width = n % 4 == 0 ? 1 : 0;
    expect_parity(build_mesh(c, c.columns, c.rows_between), options_for(c, false),
                  "radius course " + std::to_string(n) + ": " + json.dump(), clo);
  }
}

/** `c` solved with `o` serially and on OpenCL, every refinement pass's time compared (relative
 *  `discrete_tol` for the DP passes, `polish_tol` for the polish; the same simulations when
 *  `same_simulations`). Returns {serial, device}. */
std::pair<model::SkiResult, model::SkiResult> solved_on_both(const Course& c, SolveOptions o,
                                                             double discrete_tol, double polish_tol,
                                                             bool same_simulations) {
  o.progress = false;
  o.backend = model::Backend::kSerial;
  model::SkiResult serial = solve_course(c, o);
  o.backend = model::Backend::kOpenCl;
  model::SkiResult device = solve_course(c, o);
  EXPECT_EQ(device.backend.used, model::Backend::kOpenCl);
  EXPECT_EQ(serial.refinement.passes.size(), device.refinement.passes.size());
  for (std::size_t i = 0;
       i < std::min(serial.refinement.passes.size(), device.refinement.passes.size()); ++i) {
    const auto& a = serial.refinement.passes[i];
    const auto& b = device.refinement.passes[i];
    SCOPED_TRACE(model::json_name(a.kind) + " pass " + std::to_string(i));
    EXPECT_TRUE(a.time_s && b.time_s);
    if (!(a.time_s && b.time_s)) continue;
    const double tol = a.kind == model::SkiPassKind::kPolish ? polish_tol : discrete_tol;
    EXPECT_NEAR(*b.time_s, *a.time_s, tol * *a.time_s);
    if (same_simulations) {
      EXPECT_EQ(a.simulations, b.simulations);
    }
  }
  return {std::move(serial), std::move(device)};
}

TEST(DpParity, RadiusTurnModelRefinedAndPolishedSolve) {
  OPTILINE_REQUIRE_OPENCL(rt);
  // Every pass (coarse, band passes on the refined meshes, the rows transfer and the polish)
  // gives the same time on both backends: the device's band-mesh DPs choose the serial lines.
  Course c = load_course("embedded:gs-unsymmetric");
  c.turn = TurnModel::defaults(TurnModelKind::kRadius);
  c.turn.max_lateral_g = 1.5;
  SolveOptions o;
  o.columns = 24;
  o.rows_between = 5;
  const auto [serial, device] = solved_on_both(c, o, 1e-12, 1e-12, true);
  ASSERT_TRUE(serial.time_s && device.time_s);
  EXPECT_NEAR(*device.time_s, *serial.time_s, 1e-12 * *serial.time_s);
  EXPECT_GE(serial.refinement.passes.size(), 4u);
}

TEST(DpParity, CarveTurnModelOnSeededRandomCoursesAndARefinedSolve) {
  OPTILINE_REQUIRE_OPENCL(rt);
  // The carve model (the default) on random courses with a lateral limit, and with a tight ski
  // radius so that most lines skid somewhere; VW 1 on every third.
  std::mt19937_64 rng(optiline::test::test_seed() + 2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 30; ++n) {
    auto json = random_course(rng);
    json["turn"] = {{"model", "carve"},
                    {"min_radius_m", 4 + 20 * u(rng)},
                    {"max_lateral_g", n % 2 ? 0.5 + 2.5 * u(rng) : 0.0},
                    {"skid_mu", 0.1 + 0.5 * u(rng)}};
    const Course c = parse_course(json.dump(), "carve-" + std::to_string(n));
    OpenClOptions clo;
    clo.vector_width = n % 3 == 0 ? 1 : 0;
    expect_parity(build_mesh(c, c.columns, c.rows_between), options_for(c, false),
                  "carve course " + std::to_string(n) + ": " + json.dump(), clo);
  }
  // Every pass of a refined, carried and polished default solve: the same times.
  const Course c = load_course("embedded:gs-unsymmetric-realistic");
  ASSERT_EQ(c.turn.kind, TurnModelKind::kCarve);
  SolveOptions o;
  o.columns = 24;
  o.rows_between = 3;
  // The discrete passes agree to the DP's parity; the polish stops on a relative change of
  // 1e-10 and from starts that differ in the last bits ends within about 1e-8.
  const auto [serial, device] = solved_on_both(c, o, 1e-9, 1e-7, false);
  ASSERT_TRUE(serial.time_s && device.time_s);
  EXPECT_NEAR(*device.time_s, *serial.time_s, 1e-7 * *serial.time_s);
  ASSERT_TRUE(serial.refinement.check && device.refinement.check);
  EXPECT_NEAR(*device.refinement.check->fine_time_s, *serial.refinement.check->fine_time_s,
              1e-7 * *serial.refinement.check->fine_time_s);
}

TEST(DpParity, AnEscalatedAnswerIsTheSameOnBothBackends) {
  OPTILINE_REQUIRE_OPENCL(rt);
  // The chain of cycloids at its own mesh escalates once (the escalation of
  // src/ski/README.md §Honest convergence): the check's band passes run on the device too, and
  // both backends hand on the same finer answer and check it the same way.
  const Course c = load_course("embedded:chain-of-cycloids");
  const auto [serial, device] = solved_on_both(c, SolveOptions{}, 1e-9, 1e-7, false);
  ASSERT_TRUE(serial.time_s && device.time_s);
  EXPECT_NEAR(*device.time_s, *serial.time_s, 1e-7 * *serial.time_s);
  EXPECT_EQ(device.refinement.converged, serial.refinement.converged);
  ASSERT_TRUE(serial.refinement.escalations && device.refinement.escalations);
  ASSERT_EQ(device.refinement.escalations->size(), serial.refinement.escalations->size());
  for (std::size_t i = 0; i < serial.refinement.escalations->size(); ++i) {
    const auto& a = (*serial.refinement.escalations)[i];
    const auto& b = (*device.refinement.escalations)[i];
    EXPECT_EQ(b.fine_rows_between, a.fine_rows_between);
    ASSERT_TRUE(a.fine_time_s && b.fine_time_s);
    EXPECT_NEAR(*b.fine_time_s, *a.fine_time_s, 1e-7 * *a.fine_time_s);
  }
  ASSERT_TRUE(serial.refinement.check && device.refinement.check);
  EXPECT_NEAR(*device.refinement.check->fine_time_s, *serial.refinement.check->fine_time_s,
              1e-7 * *serial.refinement.check->fine_time_s);
}

Course fixed_course(double mu, double k) {
  nlohmann::json c = {{"format", "optiline-course/1"},
                      {"name", "fixed"},
                      {"slope_deg", 15},
                      {"corridor", {{"x_min", -15}, {"x_max", 15}}},
                      {"start", {{"x", 0}, {"y", 0}}},
                      {"gates",
                       {{{"x", 4}, {"y", 15}, {"pass", "right"}, {"width", 8}},
                        {{"x", -3}, {"y", 30}, {"pass", "left"}},
                        {{"x", 5}, {"y", 45}, {"pass", "right"}}}},
                      {"finish", {{"x_min", -5}, {"x_max", 5}, {"y", 60}}},
                      {"skier", {{"mu", mu}, {"k", k}}},
                      {"mesh", {{"columns", 24}, {"rows_between", 2}}}};
  return parse_course(c.dump(), "fixed");
}

TEST(DpParity, StagedBackPointersGiveTheSameLine) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0.12, 0.05);
  const Mesh mesh = build_mesh(c, c.columns, c.rows_between);
  // Room for the values (8 buffers of one edge row), x and the counters, and a few rows of
  // back-pointers only (the mesh has 12 edge rows): the ring streams back in stages.
  const std::uint64_t cells = 24 * 24;
  for (std::uint64_t rows_room : {1, 3}) {
    OpenClOptions clo;
    clo.max_device_bytes = 8 * cells * 8 + 8192 + rows_room * cells * 4;
    expect_parity(mesh, options_for(c, false), "ring of " + std::to_string(rows_room), clo);
  }
}

TEST(DpOpenCl, RefusesAMeshTooBigForTheDevice) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0, 0);
  const Mesh mesh = build_mesh(c, c.columns, c.rows_between);
  OpenClOptions clo;
  clo.max_device_bytes = 1000;
  model::BackendInfo info;
  try {
    solve_dp_opencl(mesh, options_for(c, false), clo, info);
    FAIL() << "no refusal";
  } catch (const core::DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh too big for the OpenCL device"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("CL_DEVICE_MAX_MEM_ALLOC_SIZE"), std::string::npos);
  }
}

TEST(DpOpenCl, RecordsBackendInfo) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0.12, 0.05);
  const Mesh mesh = build_mesh(c, 8, 1);
  model::BackendInfo info;
  solve_dp_opencl(mesh, options_for(c, false), {}, info);
  EXPECT_EQ(info.used, model::Backend::kOpenCl);
  EXPECT_EQ(info.platform, rt->device().platform_name);
  EXPECT_EQ(info.device, rt->device().name);
  EXPECT_EQ(model::json_name(info.device_type), cl::device_kind_name(rt->device().kind));
  EXPECT_EQ(info.driver_version, rt->device().driver_version);
  EXPECT_EQ(info.precision, model::KernelPrecision::kDouble);
  EXPECT_NE(info.build_options.find("-cl-std=CL1.2"), std::string::npos) << info.build_options;
  EXPECT_EQ(info.build_options.find("fast-relaxed"), std::string::npos);
}

TEST(DpOpenCl, UnknownDeviceFilterIsADeviceError) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0, 0);
  const Mesh mesh = build_mesh(c, 4, 0);
  OpenClOptions clo;
  clo.device_filter = "no-such-device-xyz";
  model::BackendInfo info;
  EXPECT_THROW(solve_dp_opencl(mesh, options_for(c, false), clo, info), core::DeviceError);
}

TEST(DpOpenCl, NumericModelIsRefusedAndExactRunsSerially) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0.12, 0.05);
  const Mesh mesh = build_mesh(c, 4, 0);
  auto o = options_for(c, false);
  o.model = SegmentModelKind::kNumeric;
  model::BackendInfo info;
  EXPECT_THROW(solve_dp_opencl(mesh, o, {}, info), core::DeviceError);
  o.model = SegmentModelKind::kClosed;
  o.exact = true;
  const DpSolution exact = solve_dp_opencl(mesh, o, {}, info);
  EXPECT_EQ(info.used, model::Backend::kSerial);
  EXPECT_NE(info.fallback_reason.find("exact mode"), std::string::npos);
  const DpSolution serial = solve_dp_serial(mesh, o);
  EXPECT_EQ(exact.nodes, serial.nodes);
  EXPECT_EQ(exact.time_s, serial.time_s);
}

// The float kernel is a separate named option: its line is re-timed in double and may differ
// from the double line only by near-ties, so its time stays within 1e-4 relative (README states
// the measured error).
TEST(DpOpenCl, FloatKernelLineIsReTimedInDoubleAndClose) {
  OPTILINE_REQUIRE_OPENCL(rt);
  std::vector<Course> courses = {fixed_course(0, 0), fixed_course(0.12, 0.05)};
  for (const auto& name : embedded_course_names())
    courses.push_back(load_course("embedded:" + name));
  double worst = 0;
  for (const auto& c : courses) {
    for (int vw : {0, 1}) {
      SCOPED_TRACE(c.name + " VW " + std::to_string(vw));
      const Mesh mesh = build_mesh(c, std::min(c.columns, 32), c.rows_between);
      const auto o = options_for(c, false);
      OpenClOptions clo;
      clo.precision = model::KernelPrecision::kFloat;
      clo.vector_width = vw;
      model::BackendInfo info;
      const DpSolution f = solve_dp_opencl(mesh, o, clo, info);
      EXPECT_EQ(info.precision, model::KernelPrecision::kFloat);
      EXPECT_NE(info.build_options.find("-DSKI_FLOAT=1"), std::string::npos);
      const DpSolution d = solve_dp_serial(mesh, o);
      ASSERT_EQ(f.feasible, d.feasible);
      if (!d.feasible) continue;
      const DpSolution again = simulate_line(mesh, o, f.nodes);  // the double pass it reports
      EXPECT_EQ(f.time_s, again.time_s);
      // On these courses float picks the double DP's line (README: measured, 2.3e-16 apart)
      EXPECT_EQ(f.nodes, d.nodes);
      EXPECT_NEAR(f.time_s, d.time_s, 1e-12 * d.time_s);
      worst = std::max(worst, std::fabs(f.time_s - d.time_s) / d.time_s);
    }
  }
  std::printf("float kernel: largest |t_float - t_double| / t_double = %.2e over %zu courses\n",
              worst, courses.size());
}

TEST(DpOpenCl, FacadeRunsOpenClWhenAsked) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0.12, 0.05);
  SolveOptions so;
  so.backend = model::Backend::kOpenCl;
  so.columns = 12;
  so.progress = false;
  const auto res = solve_course(c, so);
  EXPECT_EQ(res.backend.used, model::Backend::kOpenCl);
  EXPECT_TRUE(res.backend.fallback_reason.empty());
  so.backend = model::Backend::kSerial;
  const auto ser = solve_course(c, so);
  ASSERT_TRUE(res.time_s && ser.time_s);
  // Every discrete pass agrees to 1e-12 (DpParity.*); the carve model's polish (the default)
  // stops on a relative change of 1e-10 and from lines that differ in the last bits ends within
  // about 1e-8 (measured 5.7e-9 here).
  EXPECT_NEAR(*res.time_s, *ser.time_s, 1e-7 * *ser.time_s);
  ASSERT_EQ(res.line.size(), ser.line.size());
  for (std::size_t r = 0; r < ser.line.size(); ++r)
    EXPECT_EQ(res.line[r].column, ser.line[r].column);
}

/** The turn at row r of a line (node index per row), computed operation by operation as both
 *  backends compute it (dp.cpp make_edge_row and the radius row; kernels/ski_dp.cl): cos(delta)
 *  for eq. 29, the cross s and the chord |AC|^2 for the radius rule. */
struct LineTurn {
  double cos_delta = 0, s = 0, chord2 = 0;
};
LineTurn turn_at(const Mesh& mesh, const std::vector<int>& nodes, int r) {
  auto x = [&](int row) {
    return mesh.rows[static_cast<std::size_t>(row)]
        .x_m[static_cast<std::size_t>(nodes[static_cast<std::size_t>(row)])];
  };
  auto y = [&](int row) { return mesh.rows[static_cast<std::size_t>(row)].y_m; };
  auto unit = [&](int a) {  // edge from row a to row a + 1
    const double dx = x(a + 1) - x(a), dy = y(a + 1) - y(a);
    const double l = std::sqrt(dx * dx + dy * dy);
    return std::pair{dx / l, dy / l};
  };
  const auto [upx, upy] = unit(r - 1);
  const auto [ux, uy] = unit(r);
  const double dax = x(r + 1) - x(r - 1), day = y(r + 1) - y(r - 1);
  return {upx * ux + upy * uy, upx * uy - upy * ux, dax * dax + day * day};
}

/** The interior turns of a solution's line. */
std::vector<LineTurn> line_turns(const Mesh& mesh, const DpSolution& s) {
  std::vector<LineTurn> out;
  for (int r = 1; r + 1 < mesh.row_count(); ++r) out.push_back(turn_at(mesh, s.nodes, r));
  return out;
}

// Parity where the comparison itself decides: a course whose optimal line turns exactly at
// eq. 29's `upper` (cos(delta) == upper to the last bit: f = 1 there, not upper^power) and
// exactly at the radius rule's carving limit (s^2 q == |AC|^2: carved, not stopped), solved on
// both backends to 1e-12. Each threshold is set from a turn of the line (found by trying the
// line's turns until the line solved with it still takes a turn on it), and the test asserts the
// serial line really takes such a turn, so a backend deciding the boundary the other way must
// change the time or the line.
TEST(DpParity, TurnsExactlyOnTheThresholds) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const Course c = fixed_course(0.05, 0.02);
  const Mesh mesh = build_mesh(c, 12, 2);

  // Eq. 29: upper set to the cosine of one of the line's turns.
  {
    DpOptions o = options_for(c, false);
    o.turn = TurnModel::defaults(TurnModelKind::kPenalty);
    o.penalty.lower = 0.2;
    const DpSolution first = solve_dp_serial(mesh, o);
    ASSERT_TRUE(first.feasible);
    bool on_line = false;
    for (const LineTurn& t : line_turns(mesh, first)) {
      if (!(t.cos_delta < 1 && t.cos_delta > o.penalty.lower)) continue;
      DpOptions at = o;
      at.penalty.upper = t.cos_delta;
      const DpSolution s = solve_dp_serial(mesh, at);
      ASSERT_TRUE(s.feasible);
      for (const LineTurn& u : line_turns(mesh, s)) on_line |= u.cos_delta == at.penalty.upper;
      if (!on_line) continue;
      expect_parity(mesh, at, "eq. 29 upper = " + std::to_string(at.penalty.upper));
      OpenClOptions scalar;
      scalar.vector_width = 1;
      expect_parity(mesh, at, "eq. 29 upper, VW 1", scalar);
      break;
    }
    EXPECT_TRUE(on_line) << "no turn of the line sits on upper";
  }

  // Radius rule: R_min such that 4 R_min^2 = q with s^2 q == |AC|^2 exactly for one turn.
  {
    DpOptions o = options_for(c, false);
    o.turn.kind = TurnModelKind::kRadius;
    o.turn.min_radius_m = 2;
    const DpSolution first = solve_dp_serial(mesh, o);
    ASSERT_TRUE(first.feasible);
    bool on_line = false;
    for (const LineTurn& t : line_turns(mesh, first)) {
      if (!(t.s != 0)) continue;
      // The radius whose q puts this turn exactly on the limit, if one exists in doubles.
      std::optional<double> radius;
      const double q0 = t.chord2 / (t.s * t.s);
      double r = std::sqrt(q0 / 4);
      for (int k = 0; k < 8; ++k) r = std::nextafter(r, 0.0);
      for (int k = 0; k < 16 && !radius; ++k, r = std::nextafter(r, 1e9)) {
        const double q =
            RadiusRule::make({.kind = TurnModelKind::kRadius, .min_radius_m = r}, o.skier.g_mps2).q;
        if (t.s * t.s * q == t.chord2) radius = r;
      }
      if (!radius || *radius > 1000) continue;
      DpOptions at = o;
      at.turn.min_radius_m = *radius;
      const double q = RadiusRule::make(at.turn, o.skier.g_mps2).q;
      const DpSolution s = solve_dp_serial(mesh, at);
      if (!s.feasible) continue;
      for (const LineTurn& u : line_turns(mesh, s)) on_line |= u.s * u.s * q == u.chord2;
      if (!on_line) continue;
      expect_parity(mesh, at, "radius limit R_min = " + std::to_string(*radius));
      OpenClOptions scalar;
      scalar.vector_width = 1;
      expect_parity(mesh, at, "radius limit, VW 1", scalar);
      break;
    }
    EXPECT_TRUE(on_line) << "no turn of the line sits on the carving limit";
  }

  // Carve model: the ski's carvable curvature 1 / R_ski equal to one turn's Menger curvature
  // 2 |s| / |AC| (kappa == kc: carved whole, on the edge of a skid), with and without the
  // athlete's lateral limit.
  for (const double lateral_g : {0.0, 2.5}) {
    DpOptions o = options_for(c, false);
    o.turn = TurnModel::defaults(TurnModelKind::kCarve);
    o.turn.max_lateral_g = lateral_g;
    const DpSolution first = solve_dp_serial(mesh, o);
    ASSERT_TRUE(first.feasible);
    bool on_line = false;
    for (const LineTurn& t : line_turns(mesh, first)) {
      if (!(t.s != 0)) continue;
      const double kappa = 2.0 * std::fabs(t.s) / std::sqrt(t.chord2);
      std::optional<double> radius;
      double r = 1 / kappa;
      for (int k = 0; k < 8; ++k) r = std::nextafter(r, 0.0);
      for (int k = 0; k < 16 && !radius; ++k, r = std::nextafter(r, 1e9))
        if (1 / r == kappa) radius = r;
      if (!radius || *radius > 1000) continue;
      DpOptions at = o;
      at.turn.min_radius_m = *radius;
      const DpSolution s = solve_dp_serial(mesh, at);
      ASSERT_TRUE(s.feasible);
      for (const LineTurn& u : line_turns(mesh, s))
        on_line |= 2.0 * std::fabs(u.s) / std::sqrt(u.chord2) == 1 / *radius;
      if (!on_line) continue;
      expect_parity(mesh, at,
                    "carve R_ski = " + std::to_string(*radius) + ", lateral " +
                        std::to_string(lateral_g) + " g");
      OpenClOptions scalar;
      scalar.vector_width = 1;
      expect_parity(mesh, at, "carve R_ski, VW 1", scalar);
      break;
    }
    EXPECT_TRUE(on_line) << "no turn of the line sits on the ski's carving limit";
  }
}

}  // namespace
}  // namespace optiline::ski
