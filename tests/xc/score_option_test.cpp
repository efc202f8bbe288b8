// The XC engine's option errors name what the option means ("rule set", "flight number"),
// never a command-line flag (src/cli maps them: XcCli.OptionErrorsNameTheFlag).
#include <gtest/gtest.h>

#include <string>

#include "core/atomic_file.hpp"
#include "xc/flight_detect.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/score_option.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

TEST(ScoreOption, UnknownRuleSetNamesTheRuleSet) {
  try {
    load_rules("nosuch");
    ADD_FAILURE() << "no error";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), ScoreOption::kRules);
    EXPECT_EQ(e.where(), "rule set");
    EXPECT_EQ(std::string(e.what()).rfind("rule set: unknown rule set \"nosuch\"", 0), 0u)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
}

TEST(ScoreOption, MissingFlightNamesTheFlightNumber) {
  const std::string path =
      std::string(OPTILINE_SOURCE_DIR) + "/examples/sim-flat-triangle-seed3.igc";
  const IgcFile igc = parse_igc(core::read_file(path, 1 << 24), path);
  ASSERT_EQ(detect_flights(igc).flights.size(), 1u);
  ScoreOptions o;
  o.flight = 1;  // the second flight (0-based)
  try {
    score_flight(igc, load_rules("xcontest"), o);
    ADD_FAILURE() << "no error";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), ScoreOption::kFlight);
    EXPECT_EQ(e.message(), "flight 2 does not exist (" + path + " has 1 flights)");
    EXPECT_EQ(std::string(e.what()), "flight number: " + e.message());
  }
  o.flight = 0;  // the first one exists
  EXPECT_NO_THROW(score_flight(igc, load_rules("xcontest"), o));
}

}  // namespace
}  // namespace optiline::xc
