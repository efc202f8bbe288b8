// Options take one value per flag, so an input named after an option is an input: `report
// COURSE --run a.csv FLIGHT.igc` used to read the flight as a second run (CLI11 lets a vector
// option go on eating arguments), and `ski --run a.csv COURSE` lost its course.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using optiline::test::out_dir;
using optiline::test::run_optiline;
using optiline::test::slurp;

const fs::path kExamples = fs::path(OPTILINE_SOURCE_DIR) / "examples";
const std::string kCourse = "embedded:gs-unsymmetric-realistic.json";
const std::string kRun = (kExamples / "gs-unsymmetric-realistic-run-cleo.csv").string();
const std::string kFlight = (kExamples / "sim-fai-triangle-seed7.igc").string();

TEST(OptionOrder, AnInputAfterARunIsAnInput) {
  const fs::path d = out_dir("report");
  const int rc = run_optiline(
      {"report", kCourse, "--run", kRun, kFlight, "--no-timings", "-o", (d / "r").string()},
      d / "out.txt");
  ASSERT_EQ(rc, 0) << slurp(d / "out.txt");
  EXPECT_TRUE(fs::exists(d / "r/plates/1-ski-runs-course.png")) << "the run is a run";
  EXPECT_TRUE(fs::exists(d / "r/plates/2-xc-map.png")) << "the flight is a flight";
}

TEST(OptionOrder, ACourseAfterRunAndAthleteIsTheCourse) {
  const fs::path d = out_dir("ski");
  const int rc = run_optiline(
      {"ski", "--run", kRun, "--athlete", "Cleo", kCourse, "-o", (d / "s.json").string()},
      d / "out.txt");
  ASSERT_EQ(rc, 0) << slurp(d / "out.txt");
  const auto j = nlohmann::json::parse(slurp(d / "s.json"));
  ASSERT_EQ(j.at("runs").size(), 1u);
  EXPECT_EQ(j.at("runs").at(0).at("athlete"), "Cleo");
}

TEST(OptionOrder, ASecondValueAfterOneFlagIsRefusedNotSwallowed) {
  // `ski` takes one course: a second value after one --run is an argument it does not expect
  // (exit 2, named), never quietly a second run. Repeat the flag for that.
  const fs::path d = out_dir("two");
  const int rc = run_optiline({"ski", kCourse, "--run", kRun, kRun, "-o", (d / "s.json").string()},
                              d / "out.txt");
  EXPECT_EQ(rc, 2) << slurp(d / "out.txt");
  EXPECT_NE(slurp(d / "out.txt").find("not expected: " + kRun), std::string::npos)
      << slurp(d / "out.txt");
  EXPECT_FALSE(fs::exists(d / "s.json"));
}

}  // namespace
