#pragma once
/** Subcommand registry: each src/cli/<name>_command.cpp registers one subcommand at static
 *  initialisation; main() builds the CLI11 parser from the registry. Only src/cli catches
 *  exceptions and turns them into exit codes (core/errors.hpp). */
#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "model/ski_result.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "xc/scorer.hpp"

namespace optiline::cli {

/** Runs a configured subcommand and returns its exit code. */
using CommandRun = std::function<int()>;

/** A subcommand: name, one-line help, and a function that adds its options to `app`
 *  (binding them to state it owns) and returns the function that runs it. */
struct CommandSpec {
  std::string name;
  std::string description;
  std::function<CommandRun(CLI::App& app)> configure;
  int order = 100;  ///< position in --help
};

/** Adds a subcommand to the registry; returns a dummy for `static const int x = ...`. */
int register_command(CommandSpec spec);

/** Writes `text` to `path` atomically, or to stdout when `path` is empty or "-". */
void write_output(const std::string& path, const std::string& text);

/** The bytes of an input file, or of the embedded example `embedded:NAME` (NAME or NAME.json).
 *  Throws core::InputError. */
std::string read_input_text(const std::string& input);

/** Athletes' runs to compare with the optimal line (--run, --athlete, --fit-skier). */
struct RunArgs {
  std::vector<std::string> runs;
  std::vector<std::string> athletes;
  bool fit_skier = false;
  std::string timing;   ///< --timing: the timing system's official times (CSV)
  std::string compare;  ///< --compare A,B: two runs head to head
};

/** Adds --run, --athlete, --fit-skier and --timing (athletes' runs against the optimal line) to
 *  `app`. */
void add_run_options(CLI::App& app, RunArgs& args);

/** Throws core::InputError when --athlete, --fit-skier, --timing or --compare come without
 *  --run, or there are more athletes than runs. */
void check_run_args(const RunArgs& args);

/** Adds --max-time, --max-memory and --max-nodes (the XC search limits) to `app`, bound to
 *  `options`' fields of the same meaning. */
void add_search_limit_options(CLI::App& app, xc::ScoreOptions& options);

/** The enum value whose JSON name is `text` (OPTILINE_JSON_ENUM), so a flag takes the words the
 *  result writes; any other text is an input error at `flag_name` listing the names. */
template <typename Enum>
Enum enum_flag(const char* flag_name, const std::string& text) {
  if (const auto value = model::from_json_name<Enum>(text)) return *value;
  throw core::InputError(
      flag_name, "expected " + model::json_names_text<Enum>(false) + ", got \"" + text + "\"");
}

/** The turn-model flags (--turn-model, --min-radius, --max-lateral-g) as parsed. */
struct TurnArgs {
  std::string model;                         ///< "" (the course's), carve, penalty or radius
  double min_radius_m = 0;                   ///< --min-radius, m (when given)
  double max_lateral_g = 0;                  ///< --max-lateral-g, g (when given)
  CLI::Option* min_radius_option = nullptr;  ///< set by add_turn_options
  CLI::Option* max_lateral_option = nullptr;
};

/** Adds --turn-model, --min-radius and --max-lateral-g to `app`, bound to `args`. */
void add_turn_options(CLI::App& app, TurnArgs& args);

/** Sets `options`' turn model and radius parameters from the flags that were given; an unknown
 *  model name is an input error at --turn-model (the ranges are the engine's to check). */
void apply_turn_options(const TurnArgs& args, ski::SolveOptions& options);

/** The given turn flags as text, for keys that must change when they do ("" when none). */
std::string turn_options_key(const TurnArgs& args);

/** Analyses `args.runs` (with `args.athletes` in the same order, timed from `args.timing`'s
 *  rows where it has them) against the solved `result`; --athlete, --fit-skier or --timing
 *  without --run is an input error. */
void attach_runs(const ski::Course& course, model::SkiResult& result,
                 const ski::SolveOptions& solve, const RunArgs& args);

/** Prints the runs of `result` grouped per athlete (best, mean, spread) and, with --compare, the
 *  two runs head to head, as text on `out`; nothing without runs. */
void print_athletes(const model::SkiResult& result, std::FILE* out);

}  // namespace optiline::cli
