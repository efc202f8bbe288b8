// Course parsing and validation: every rule of the course file (src/ski/README.md §Course file) has
// a case that must fail with the field's JSON pointer and the reason.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "ski/course.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

const char* kValid = R"({
  "format": "optiline-course/1",
  "name": "Test",
  "description": "a test",
  "slope_deg": 15,
  "corridor": {"x_min": -15, "x_max": 15},
  "start": {"x": 0, "y": 0},
  "gates": [{"x": 4, "y": 15, "pass": "right", "width": 8}, {"x": -3, "y": 30, "pass": "left"},
            {"x": 1, "y": 40, "pass": "through"}],
  "finish": {"x_min": -5, "x_max": 5, "y": 120},
  "skier": {"mu": 0.1, "k": 0.01, "g": 9.8, "carry": 0.9},
  "penalty": {"upper": 0.97, "lower": 0.4, "power": 3},
  "mesh": {"columns": 16, "rows_between": 2},
  "clearance": 0.5,
  "model": "numeric"
})";

/** Replaces the first occurrence of `from` in the valid course with `to`. */
std::string edit(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

/** Expects an InputError whose text holds `where` and `why`. */
void expect_error(const std::string& text, const std::string& where, const std::string& why) {
  try {
    (void)parse_course(text, "c.json");
    ADD_FAILURE() << "accepted; expected an error at " << where;
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), where) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

TEST(Course, ParsesEveryField) {
  const Course c = parse_course(kValid, "c.json");
  EXPECT_EQ(c.name, "Test");
  EXPECT_EQ(c.description, "a test");
  EXPECT_EQ(c.source, "c.json");
  EXPECT_EQ(c.slope_deg, 15);
  EXPECT_EQ(c.corridor_x_min_m, -15);
  EXPECT_EQ(c.corridor_x_max_m, 15);
  ASSERT_EQ(c.gates.size(), 3u);
  EXPECT_EQ(c.gates[0].pass, GatePass::kRight);
  EXPECT_EQ(c.gates[0].line_x_min_m, 4.5);  // pole + clearance
  EXPECT_EQ(c.gates[0].line_x_max_m, 12);   // pole + width
  EXPECT_EQ(c.gates[1].pass, GatePass::kLeft);
  EXPECT_EQ(c.gates[1].line_x_min_m, -15);  // corridor edge: no width
  EXPECT_EQ(c.gates[1].line_x_max_m, -3.5);
  EXPECT_EQ(c.gates[2].pass, GatePass::kThrough);
  EXPECT_EQ(c.gates[2].line_x_min_m, 1);
  EXPECT_EQ(c.gates[2].line_x_max_m, 1);
  EXPECT_EQ(c.finish_x_min_m, -5);
  EXPECT_EQ(c.finish_y_m, 120);
  EXPECT_EQ(c.skier.mu, 0.1);
  EXPECT_EQ(c.skier.k_per_m, 0.01);
  EXPECT_EQ(c.skier.g_mps2, 9.8);
  EXPECT_EQ(c.skier.carry, 0.9);
  EXPECT_EQ(c.penalty.upper, 0.97);
  EXPECT_EQ(c.penalty.lower, 0.4);
  EXPECT_EQ(c.penalty.power, 3);
  EXPECT_EQ(c.columns, 16);
  EXPECT_EQ(c.rows_between, 2);
  EXPECT_EQ(c.clearance_m, 0.5);
  EXPECT_EQ(c.model, SegmentModelKind::kNumeric);
}

TEST(Course, DefaultsForOptionalFields) {
  const Course c = test::course_from(R"("slope_deg": 20, "corridor": {"x_min": -1, "x_max": 1},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": 0, "x_max": 0, "y": 5})");
  EXPECT_EQ(c.name, "test");
  EXPECT_TRUE(c.gates.empty());
  EXPECT_EQ(c.skier.mu, 0);
  EXPECT_EQ(c.skier.g_mps2, 9.81);
  EXPECT_EQ(c.penalty.upper, 0.98);
  EXPECT_EQ(c.columns, 64);
  EXPECT_EQ(c.rows_between, 3);
  EXPECT_EQ(c.model, SegmentModelKind::kClosed);
}

TEST(Course, SyntaxErrorNamesTheLine) {
  try {
    (void)parse_course("{\n \"format\": \"optiline-course/1\",\n \"slope_deg\": NaN\n}", "c.json");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "c.json:3") << e.what();
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos);
  }
}

/** One broken field: `from` in the valid course replaced by `to`, the error's place and reason. */
struct BadEdit {
  const char* from;
  const char* to;
  const char* where;
  const char* why;
};

TEST(Course, EveryValidationRule) {
  // Whole documents of the wrong shape.
  expect_error("[1]", "c.json#/", "expected an object");
  expect_error(
      R"({"format": "optiline-course/1", "slope_deg": 15, "corridor": {"x_min": -1, "x_max": 1},
      "start": {"x": 0, "y": 0}, "finish": {"x_min": 0, "x_max": 0, "y": 9}, "gates": {"x": 0}})",
      "c.json#/gates", "expected an array");
  const BadEdit cases[] = {
      // Structure and types.
      {"\"format\": \"optiline-course/1\"", "\"format\": \"optiline-course/2\"", "c.json#/format",
       "optiline-course/1"},
      {"\"format\": \"optiline-course/1\",", "", "c.json#/", "missing field \"format\""},
      {"\"name\": \"Test\"", "\"nmae\": \"Test\"", "c.json#/nmae", "unknown field"},
      {"\"name\": \"Test\"", "\"name\": 3", "c.json#/name", "expected a string"},
      {"\"slope_deg\": 15", "\"slope_deg\": \"15\"", "c.json#/slope_deg", "expected a number"},
      {"\"slope_deg\": 15", "\"slope_deg\": 1e999", "c.json:5", "number overflow"},
      {"\"slope_deg\": 15", "\"slope_deg\": 90", "c.json#/slope_deg", "(0, 90)"},
      {"\"slope_deg\": 15", "\"slope_deg\": 0", "c.json#/slope_deg", "(0, 90)"},
      {"\"slope_deg\": 15,", "", "c.json#/", "missing field \"slope_deg\""},
      // Corridor, start, finish.
      {"\"x_min\": -15, \"x_max\": 15", "\"x_min\": 15, \"x_max\": -15", "c.json#/corridor/x_max",
       "must exceed x_min"},
      {"\"corridor\": {\"x_min\": -15,", "\"corridor\": {\"width\": 3, \"x_min\": -15,",
       "c.json#/corridor/width", "unknown field"},
      {"\"corridor\": {\"x_min\": -15, \"x_max\": 15}", "\"corridor\": [-15, 15]",
       "c.json#/corridor", "expected an object"},
      {"\"start\": {\"x\": 0, \"y\": 0}", "\"start\": {\"x\": 20, \"y\": 0}", "c.json#/start/x",
       "outside the corridor"},
      {"\"start\": {\"x\": 0, \"y\": 0}", "\"start\": {\"x\": 0}", "c.json#/start",
       "missing field \"y\""},
      {"\"x_min\": -5, \"x_max\": 5, \"y\": 120", "\"x_min\": 5, \"x_max\": -5, \"y\": 120",
       "c.json#/finish/x_max", "must not be less"},
      {"\"x_min\": -5, \"x_max\": 5, \"y\": 120", "\"x_min\": -25, \"x_max\": 5, \"y\": 120",
       "c.json#/finish/x_min", "outside the corridor"},
      {"\"x_min\": -5, \"x_max\": 5, \"y\": 120", "\"x_min\": -5, \"x_max\": 25, \"y\": 120",
       "c.json#/finish/x_max", "outside the corridor"},
      {"\"x_min\": -5, \"x_max\": 5, \"y\": 120", "\"x_min\": -5, \"x_max\": 5, \"y\": -1",
       "c.json#/finish/y", "below the start"},
      // Gates.
      {"{\"x\": 4, \"y\": 15, \"pass\": \"right\", \"width\": 8}",
       "{\"x\": 4, \"y\": 15, \"pass\": \"outside\"}", "c.json#/gates/0/pass",
       "\"left\", \"right\" or \"through\""},
      {"{\"x\": 4, \"y\": 15, \"pass\": \"right\", \"width\": 8}", "{\"x\": 4, \"y\": 15}",
       "c.json#/gates/0", "missing field \"pass\""},
      {"\"width\": 8", "\"width\": -2", "c.json#/gates/0/width", "must not be negative"},
      {"\"width\": 8", "\"width\": 0.25", "c.json#/gates/0/width", "must exceed the clearance"},
      {"\"width\": 8", "\"width\": 20", "c.json#/gates/0/width", "leaves the corridor"},
      {"\"width\": 8", "\"widht\": 8", "c.json#/gates/0/widht", "unknown field"},
      {"{\"x\": 1, \"y\": 40, \"pass\": \"through\"}",
       "{\"x\": 1, \"y\": 40, \"pass\": \"through\", \"width\": 2}", "c.json#/gates/2/width",
       "takes no width"},
      {"{\"x\": -3, \"y\": 30,", "{\"x\": -3, \"y\": 15,", "c.json#/gates/1/y",
       "greater than 15 (gate 1, the previous gate)"},
      // On gate 1's row, gate 2's panel (pole to gate line's end) reaches into gate 1's.
      {"{\"x\": -3, \"y\": 30,", "{\"x\": 6, \"y\": 15,", "c.json#/gates/1/y",
       "the panels of gate 1 (x 4 to 12) and gate 2 (x -15 to 6) overlap on the row y = 15"},
      // Gate 1 is passed at x >= 4.5, gate 2 at x <= -3.5: 8 m across in 1 m down is 82.9 deg
      // from the fall line (refused; in 2 m, 76 deg, ParsesGatesATraverseApart accepts it).
      {"{\"x\": -3, \"y\": 30,", "{\"x\": -3, \"y\": 16,", "c.json#/gates/1/x",
       "gate 2's passing side cannot be reached from gate 1's passing side inside the corridor "
       "[-15, 15]: the line must move 8.00 m across in 1.00 m down the slope, 82.9 deg"},
      // The through gate 3 at x 14, 0.5 m above the finish line [-5, 5]: 9 m across.
      {"{\"x\": 1, \"y\": 40,", "{\"x\": 14, \"y\": 119.5,", "c.json#/finish/y",
       "the finish line cannot be reached from gate 3's passing side"},
      {"{\"x\": -3, \"y\": 30,", "{\"x\": -3, \"y\": 10,", "c.json#/gates/1/y", "greater than 15"},
      {"{\"x\": 4, \"y\": 15,", "{\"x\": 4, \"y\": 0,", "c.json#/gates/0/y", "(the start)"},
      {"{\"x\": 1, \"y\": 40,", "{\"x\": 1, \"y\": 130,", "c.json#/gates/2/y", "above the finish"},
      {"{\"x\": -3, \"y\": 30,", "{\"x\": -16, \"y\": 30,", "c.json#/gates/1/x",
       "outside the corridor"},
      {"{\"x\": 4, \"y\": 15, \"pass\": \"right\", \"width\": 8}",
       "{\"x\": 15, \"y\": 15, \"pass\": \"right\"}", "c.json#/gates/0/x", "leaves the corridor"},
      {"\"clearance\": 0.5", "\"clearance\": -0.5", "c.json#/clearance", ">= 0"},
      // Skier, penalty, mesh, model.
      {"\"mu\": 0.1", "\"mu\": -0.1", "c.json#/skier/mu", ">= 0"},
      {"\"k\": 0.01", "\"k\": -0.01", "c.json#/skier/k", ">= 0"},
      {"\"g\": 9.8", "\"g\": 0", "c.json#/skier/g", "> 0"},
      {"\"carry\": 0.9", "\"carry\": 1.5", "c.json#/skier/carry", "(0, 1]"},
      {"\"carry\": 0.9", "\"carry\": 0.9, \"mass\": 80", "c.json#/skier/mass", "unknown field"},
      {"\"mu\": 0.1", "\"mu\": null", "c.json#/skier/mu", "expected a number, got null"},
      {"\"upper\": 0.97", "\"upper\": 1.5", "c.json#/penalty/upper", "[-1, 1]"},
      {"\"lower\": 0.4", "\"lower\": -2", "c.json#/penalty/lower", "[-1, 1]"},
      {"\"lower\": 0.4", "\"lower\": 0.99", "c.json#/penalty/lower", "must not exceed upper"},
      {"\"power\": 3", "\"power\": -1", "c.json#/penalty/power", "[0, 1000]"},
      {"\"columns\": 16", "\"columns\": 1", "c.json#/mesh/columns", "[2, 4096]"},
      {"\"columns\": 16", "\"columns\": 16.5", "c.json#/mesh/columns", "integer"},
      {"\"rows_between\": 2", "\"rows_between\": -1", "c.json#/mesh/rows_between", "[0, 1000]"},
      {"\"rows_between\": 2", "\"rows\": 2", "c.json#/mesh/rows", "unknown field"},
      {"\"model\": \"numeric\"", "\"model\": \"euler\"", "c.json#/model",
       "\"closed\" or \"numeric\""},
  };
  for (const BadEdit& c : cases) {
    SCOPED_TRACE(std::string(c.from) + " -> " + c.to);
    expect_error(edit(c.from, c.to), c.where, c.why);
  }
}

TEST(Course, ParsesGatesATraverseApart) {
  // The far side of the limit of EveryValidationRule's traverse cases: 8 m across in 2 m down
  // (76 deg from the fall line) and the through gate 9 m from the finish line 2 m above it.
  EXPECT_EQ(
      parse_course(edit("{\"x\": -3, \"y\": 30,", "{\"x\": -3, \"y\": 17,"), "c.json").gates[1].y_m,
      17);
  EXPECT_EQ(
      parse_course(edit("{\"x\": 1, \"y\": 40,", "{\"x\": 14, \"y\": 118,"), "c.json").gates[2].x_m,
      14);
}

TEST(Course, LoadsEveryEmbeddedExample) {
  const auto names = embedded_course_names();
  ASSERT_GE(names.size(), 8u);
  for (const auto& n : names) {
    const Course c = load_course("embedded:" + n);
    EXPECT_EQ(c.source, "embedded:" + n);
    EXPECT_FALSE(c.description.empty()) << n;
  }
  EXPECT_EQ(load_course("embedded:cycloid").name, "Cycloid brachistochrone");
  EXPECT_THROW((void)load_course("embedded:nonexistent"), core::InputError);
  EXPECT_THROW((void)load_course("/nonexistent/course.json"), core::InputError);
}

TEST(Course, ExampleFilesOnDiskMatchTheEmbeddedOnes) {
  const Course a = load_course(std::string(OPTILINE_SOURCE_DIR) + "/examples/gs-unsymmetric.json");
  const Course b = load_course("embedded:gs-unsymmetric.json");
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.gates.size(), 7u);
  EXPECT_EQ(a.gates.size(), b.gates.size());
}

}  // namespace
}  // namespace optiline::ski
