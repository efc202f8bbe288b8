// The facade: result contents, backend choice and fallback, convergence, every example.
#include <gtest/gtest.h>

#include <chrono>

#include "core/errors.hpp"
#include "ski/optimizer.hpp"
#include "ski/solve_option.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

SolveOptions small(int columns = 10, int rows_between = 1) {
  return test::serial_options(columns, rows_between);
}

TEST(Optimizer, FillsTheResult) {
  const Course c = test::penalty_course("embedded:gs-unsymmetric-realistic");
  const auto t0 = std::chrono::steady_clock::now();
  const model::SkiResult r = solve_course(c, small());
  const double outer_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.format, "optiline-ski-result/1");
  EXPECT_EQ(r.version, OPTILINE_VERSION);
  EXPECT_EQ(r.course.name, c.name);
  EXPECT_EQ(r.course.gates.size(), 7u);
  EXPECT_EQ(r.course.mu, 0.05);
  EXPECT_EQ(r.parameters.model, model::SkiSegmentModel::kClosed);
  EXPECT_EQ(r.mesh.columns, 10);
  EXPECT_EQ(r.mesh.rows, static_cast<int>(r.mesh.row_list.size()));
  EXPECT_EQ(r.mesh.rows, 9 + 8);
  EXPECT_EQ(r.backend.used, model::Backend::kSerial);
  ASSERT_TRUE(r.time_s.has_value());
  ASSERT_EQ(r.line.size(), static_cast<std::size_t>(r.mesh.rows));
  EXPECT_EQ(r.line.front().y, 0);
  EXPECT_EQ(r.line.back().y, 130);
  EXPECT_DOUBLE_EQ(r.line.back().t_s, *r.time_s);
  ASSERT_EQ(r.splits.size(), 7u);
  for (std::size_t g = 0; g < r.splits.size(); ++g) {
    EXPECT_EQ(r.splits[g].gate, static_cast<int>(g));
    EXPECT_GT(r.splits[g].v_mps, 0);
  }
  ASSERT_TRUE(r.no_elimination.time_s.has_value());
  EXPECT_LE(*r.no_elimination.time_s, *r.time_s);
  EXPECT_EQ(r.no_elimination.line.size(), r.line.size());
  EXPECT_GT(r.simulations, 0);
  // The solves' own wall time: measured (above zero) and within the call that ran them.
  EXPECT_GT(r.compute_ms, 0);
  EXPECT_LE(r.compute_ms, outer_ms);
  // Passes every gate on its side.
  for (const auto& n : r.line) {
    const auto& row = r.mesh.row_list[static_cast<std::size_t>(n.row)];
    if (row.kind != model::SkiRowKind::kGate) continue;
    const auto& g = r.course.gates[static_cast<std::size_t>(row.gate)];
    if (g.pass == model::SkiGatePass::kRight) {
      EXPECT_GE(n.x, g.x);
    }
    if (g.pass == model::SkiGatePass::kLeft) {
      EXPECT_LE(n.x, g.x);
    }
  }
  // The JSON has the fields the renderer reads, and reads back.
  const nlohmann::json j = r;
  EXPECT_TRUE(j.contains("time_s") && j["line"].is_array() && j.contains("no_elimination"));
  const auto back = j.get<model::SkiResult>();
  EXPECT_EQ(back.line.size(), r.line.size());
}

TEST(Optimizer, ExactModeRecordsTheHeuristicTime) {
  const Course c = test::penalty_course("embedded:gs-symmetric-friction");
  SolveOptions o = small(5, 1);
  o.exact = true;
  const model::SkiResult r = solve_course(c, o);
  ASSERT_TRUE(r.time_s && r.heuristic_time_s);
  EXPECT_LE(*r.time_s, *r.heuristic_time_s * (1 + 1e-12));
  EXPECT_TRUE(r.parameters.exact);
  EXPECT_GT(r.labels, 0);
}

TEST(Optimizer, NoEliminationMainLineIsTheLowerBound) {
  const Course c = load_course("embedded:gs-symmetric");
  SolveOptions o = small();
  o.no_elimination = true;
  const model::SkiResult r = solve_course(c, o);
  ASSERT_TRUE(r.time_s && r.no_elimination.time_s);
  EXPECT_EQ(*r.time_s, *r.no_elimination.time_s);
  EXPECT_TRUE(r.parameters.no_elimination);
}

TEST(Optimizer, ConvergenceSequence) {
  const Course c = load_course("embedded:cycloid");
  SolveOptions o = small(8, 4);
  o.convergence = {8, 16, 32};
  const model::SkiResult r = solve_course(c, o);
  ASSERT_EQ(r.convergence.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.convergence[i].columns, o.convergence[i]);
    ASSERT_TRUE(r.convergence[i].no_elimination_time_s);
    EXPECT_GT(r.convergence[i].simulations, 0);
  }
  EXPECT_LT(*r.convergence[2].no_elimination_time_s, *r.convergence[0].no_elimination_time_s);
}

TEST(Optimizer, BackendChoice) {
  const Course c = load_course("embedded:cycloid");
  SolveOptions o = small(6, 2);
  o.backend = model::Backend::kAuto;
  const model::SkiResult r = solve_course(c, o);  // OpenCL if it works, else serial
  EXPECT_EQ(r.backend.requested, model::Backend::kAuto);
  EXPECT_NE(r.backend.used, model::Backend::kAuto);
  if (r.backend.used == model::Backend::kSerial) {
    EXPECT_FALSE(r.backend.fallback_reason.empty());
  }
  o.exact = true;
  const model::SkiResult e = solve_course(c, o);
  EXPECT_EQ(e.backend.used, model::Backend::kSerial);
  EXPECT_FALSE(e.backend.fallback_reason.empty());
  o.backend = model::Backend::kOpenCl;
  EXPECT_THROW((void)solve_course(c, o), core::InputError);  // exact mode is serial only
  o.exact = false;
  o.columns = 1;
  EXPECT_THROW((void)solve_course(c, o), core::InputError);
}

// Engine errors say what the option means, never a command-line flag (src/cli maps them).
TEST(Optimizer, OptionErrorsNameTheMeaningNotAFlag) {
  const Course c = load_course("embedded:cycloid");
  auto error_of = [&](const SolveOptions& o) -> std::pair<SolveOption, std::string> {
    try {
      (void)solve_course(c, o);
    } catch (const OptionError& e) {
      return {e.option(), e.what()};
    }
    return {SolveOption::kModel, "no error"};
  };
  SolveOptions o = small(6, 1);
  o.columns = 5000;
  auto [opt, what] = error_of(o);
  EXPECT_EQ(opt, SolveOption::kColumns);
  EXPECT_EQ(what, "mesh columns (nodes per row): must be in [2, 4096], got 5000");
  o = small(6, 1);
  o.rows_between = -1;
  std::tie(opt, what) = error_of(o);
  EXPECT_EQ(opt, SolveOption::kRowsBetween);
  EXPECT_EQ(what.find("--"), std::string::npos) << what;
}

// The backend's fields are enums written under the names they always had (the result JSON is
// unchanged), and a result naming another backend, precision or device type is refused.
TEST(Optimizer, BackendInfoReadsAndWritesItsNamesStrictly) {
  model::BackendInfo b;
  b.requested = model::Backend::kAuto;
  b.used = model::Backend::kOpenCl;
  b.device_type = model::DeviceType::kAccelerator;
  b.precision = model::KernelPrecision::kFloat;
  const nlohmann::json j = b;
  EXPECT_EQ(j.at("requested"), "auto");
  EXPECT_EQ(j.at("used"), "opencl");
  EXPECT_EQ(j.at("device_type"), "accelerator");
  EXPECT_EQ(j.at("precision"), "float");
  EXPECT_EQ(nlohmann::json(model::BackendInfo{}).at("device_type"), "");  // serial: no device
  EXPECT_EQ(nlohmann::json(model::BackendInfo{}).at("used"), "serial");
  const auto back = j.get<model::BackendInfo>();
  EXPECT_EQ(back.used, model::Backend::kOpenCl);
  EXPECT_EQ(back.device_type, model::DeviceType::kAccelerator);
  EXPECT_EQ(back.precision, model::KernelPrecision::kFloat);
  for (const char* field : {"requested", "used", "device_type", "precision"}) {
    nlohmann::json bad = j;
    bad[field] = "cuda";
    EXPECT_THROW((void)bad.get<model::BackendInfo>(), nlohmann::json::exception) << field;
  }
}

TEST(Optimizer, EveryExampleSolves) {
  for (const auto& name : embedded_course_names()) {
    const Course c = load_course("embedded:" + name);
    const model::SkiResult r = solve_course(c, small(8, 1));
    EXPECT_TRUE(r.time_s.has_value()) << name;
    EXPECT_TRUE(r.no_elimination.time_s.has_value()) << name;
  }
}

}  // namespace
}  // namespace optiline::ski
