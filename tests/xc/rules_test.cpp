// Rule sets as data: every built-in set loads and cites its source; names are case-insensitive;
// a bad rule file is an input error naming the field by JSON pointer; rounding is monotone and
// rounds like JavaScript's toFixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/errors.hpp"
#include "xc/rules.hpp"

namespace optiline::xc {
namespace {

TEST(XcRules, BuiltinsLoadAndCiteTheirSource) {
  for (const std::string& n : builtin_rule_names()) {
    SCOPED_TRACE(n);
    const RuleSet rs = load_rules(n);
    EXPECT_EQ(rs.name, n);
    EXPECT_FALSE(rs.source.empty());
    EXPECT_EQ(rs.source_date.size(), 10u);  // ISO date
    EXPECT_FALSE(rs.version.empty());
    EXPECT_FALSE(rs.types.empty());
  }
  EXPECT_EQ(builtin_rule_names().size(), 7u);
}

TEST(XcRules, EncodesTheRuleTables) {
  const RuleSet x = load_rules("XContest");  // case-insensitive
  EXPECT_EQ(x.earth, geo::EarthModel::kFaiSphere);
  ASSERT_EQ(x.types.size(), 5u);
  EXPECT_EQ(x.types[2].min_leg_fraction, 0.28);
  EXPECT_EQ(x.types[4].multiplier, 1.6);
  EXPECT_EQ(x.types[3].closing.relative, 0.05);
  const RuleSet f = load_rules("FAI");
  EXPECT_EQ(f.earth, geo::EarthModel::kWgs84);
  EXPECT_EQ(f.final_decimals, 1);
  EXPECT_EQ(f.types[1].closing.fixed_km, 0.8);
  EXPECT_EQ(load_rules("fai-cylinders").types[0].cylinder_radius_km, 0.4);
  EXPECT_EQ(load_rules("fai-oar").types[0].kind, FlightKind::kOutAndReturn1);
  EXPECT_EQ(load_rules("Fai-Oar2").types[0].kind, FlightKind::kOutAndReturn2);
  const RuleSet uk = load_rules("xcleague");
  EXPECT_EQ(uk.types.size(), 10u);
  EXPECT_EQ(uk.types[4].max_leg_fraction, 0.45);
  EXPECT_EQ(uk.types[4].min_leg_fraction, 0.15);
  const RuleSet ffvl = load_rules("ffvl");
  EXPECT_EQ(ffvl.types[1].closing.free_km, 3);
}

std::string where_of(const std::string& text) {
  try {
    (void)parse_rules(text, "league.json");
  } catch (const core::InputError& e) {
    return e.where();
  }
  return "(no error)";
}

const char* kGood = R"({"format": "optiline-xc-rules/1", "name": "club", "version": "1",
  "source": "club rules", "source_date": "2024-01-01", "earth_model": "sphere",
  "types": [{"code": "free", "name": "Free", "kind": "open_distance", "multiplier": 1},
            {"code": "tri", "name": "Tri", "kind": "triangle", "multiplier": 1.5,
             "closing": {"fixed_km": 1}}]})";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const std::size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

/** One broken field: `from` in the good rule set replaced by `to`, and the pointer the error names.
 */
struct BadEdit {
  const char* from;
  const char* to;
  const char* where;
};

TEST(XcRules, BadFilesNameTheField) {
  EXPECT_EQ(where_of(kGood), "(no error)");
  const BadEdit cases[] = {
      {"\"multiplier\": 1.5", "\"multiplier\": \"x\"", "league.json#/types/1/multiplier"},
      {"\"multiplier\": 1.5", "\"multiplier\": -2", "league.json#/types/1/multiplier"},
      {"\"kind\": \"triangle\"", "\"kind\": \"square\"", "league.json#/types/1/kind"},
      {"\"fixed_km\": 1", "\"fixd_km\": 1", "league.json#/types/1/closing/fixd_km"},
      {"\"earth_model\": \"sphere\"", "\"earth_model\": \"flat\"", "league.json#/earth_model"},
      {"\"code\": \"tri\"", "\"code\": \"free\"", "league.json#/types/1/code"},
      {",\n             \"closing\": {\"fixed_km\": 1}", "", "league.json#/types/1/closing"},
      {"\"multiplier\": 1}", "\"multiplier\": 1, \"closing\": {}}", "league.json#/types/0/closing"},
      {"\"multiplier\": 1.5", "\"multiplier\": 1.5, \"min_leg_fraction\": 0.5",
       "league.json#/types/1/min_leg_fraction"},
      // A missing field is reported at the object that lacks it (core/json_reader.hpp).
      {"\"source\": \"club rules\", ", "", "league.json#/"},
      {"optiline-xc-rules/1", "optiline-xc-rules/9", "league.json#/format"},
      {"\"types\": [", "\"typos\": 1, \"types\": [", "league.json#/typos"},
      // An out-and-return closes by a fixed distance only.
      {"\"kind\": \"triangle\", \"multiplier\": 1.5,\n             \"closing\": {\"fixed_km\": 1}",
       "\"kind\": \"out_and_return_1\", \"multiplier\": 1.5, \"closing\": {\"fixed_km\": 1, "
       "\"relative\": 0.1}",
       "league.json#/types/1/closing/relative"},
  };
  for (const BadEdit& c : cases) {
    SCOPED_TRACE(std::string(c.from) + " -> " + c.to);
    EXPECT_EQ(where_of(with(c.from, c.to)), c.where);
  }
  EXPECT_EQ(where_of("{\"format\": ").rfind("league.json:", 0), 0u);  // byte offset
}

TEST(XcRules, LoadsAFileByPathAndRefusesUnknownNames) {
  const std::filesystem::path dir = OPTILINE_TEST_OUT;
  std::filesystem::create_directories(dir);
  const std::filesystem::path f = dir / "club.json";
  std::ofstream(f) << kGood;
  const RuleSet rs = load_rules(f.string());
  EXPECT_EQ(rs.name, "club");
  EXPECT_EQ(rs.origin, f.string());
  EXPECT_EQ(rs.types[1].closing.fixed_km, 1);
  EXPECT_THROW(load_rules("nosuch"), core::InputError);
  EXPECT_THROW(load_rules((dir / "missing.json").string()), core::InputError);
}

TEST(XcRules, RoundsHalfUpLikeToFixed) {
  EXPECT_EQ(round_to(0.125, 2), 0.13);  // exact tie: away from zero (toFixed)
  EXPECT_EQ(round_to(1.005, 2), 1.0);   // 1.005 is 1.00499999999999989... in binary
  EXPECT_EQ(round_to(2.675, 2), 2.67);  // likewise below the tie
  EXPECT_EQ(round_to(1.2345, 1), 1.2);
  EXPECT_EQ(round_to(1.25, 1), 1.3);
  EXPECT_EQ(round_to(465.335, 2), 465.33);  // 465.33499999999997953... in binary
  EXPECT_EQ(round_to(-0.125, 2), -0.13);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 500);
  for (int i = 0; i < 100000; ++i) {
    const double a = u(rng), b = a + u(rng) * 1e-6;
    EXPECT_LE(round_to(a, 2), round_to(b, 2));  // monotone: the bounds rely on it
  }
}

}  // namespace
}  // namespace optiline::xc
