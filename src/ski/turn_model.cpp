// Names of the turn models (turn_model.hpp).
#include "ski/turn_model.hpp"

#include "ski/course.hpp"

namespace optiline::ski {

std::string_view turn_model_name(TurnModelKind kind) {
  return kind == TurnModelKind::kRadius ? "radius" : "penalty";
}

std::optional<TurnModelKind> parse_turn_model(std::string_view name) {
  if (name == "penalty") return TurnModelKind::kPenalty;
  if (name == "radius") return TurnModelKind::kRadius;
  return std::nullopt;
}

}  // namespace optiline::ski
