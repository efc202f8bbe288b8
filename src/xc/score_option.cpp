// Names of the scoring options in engine errors (score_option.hpp).
#include "xc/score_option.hpp"

namespace optiline::xc {

std::string_view option_meaning(ScoreOption option) {
  switch (option) {
    case ScoreOption::kRules:
      return "rule set";
    case ScoreOption::kFlight:
      return "flight number";
  }
  return "option";
}

}  // namespace optiline::xc
