// The turn-model options shared by `optiline ski` and `optiline batch ski` (command.hpp).
#include "cli/command.hpp"
#include "core/errors.hpp"
#include "core/json_reader.hpp"
#include "ski/course.hpp"

namespace optiline::cli {

void add_turn_options(CLI::App& app, TurnArgs& args) {
  app.add_option("--turn-model", args.model,
                 "turn model: carve (carved and skidded turns) | penalty (paper eq. 29) | radius "
                 "(minimum carving radius); default: the course's, else carve");
  args.min_radius_option = app.add_option(
      "--min-radius", args.min_radius_m,
      "carve and radius models: smallest carved radius, m (default: the course's, else 15 = FIS "
      "GS 30 m sidecut x cos 60 deg)");
  args.max_lateral_option = app.add_option(
      "--max-lateral-g", args.max_lateral_g,
      "carve and radius models: lateral acceleration limit, g (a faster turn skids; carve "
      "default 2.5)");
}

void apply_turn_options(const TurnArgs& args, ski::SolveOptions& options) {
  if (!args.model.empty())
    options.turn_model = enum_flag<ski::TurnModelKind>("--turn-model", args.model);
  if (args.min_radius_option && *args.min_radius_option) options.min_radius_m = args.min_radius_m;
  if (args.max_lateral_option && *args.max_lateral_option)
    options.max_lateral_g = args.max_lateral_g;
}

std::string turn_options_key(const TurnArgs& args) {
  std::string key = args.model;
  if (args.min_radius_option && *args.min_radius_option)
    key += "|R" + core::json_number_text(args.min_radius_m);
  if (args.max_lateral_option && *args.max_lateral_option)
    key += "|a" + core::json_number_text(args.max_lateral_g);
  return key;
}

}  // namespace optiline::cli
