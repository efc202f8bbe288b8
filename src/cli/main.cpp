// optiline: minimum-time ski lines and XC flight scoring, with plates and reports.
// The only place that catches exceptions and picks exit codes (core/errors.hpp).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace optiline::cli {
namespace {
std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> r;
  return r;
}

/** Every option of `app` and its subcommands takes one value per flag: CLI11 lets a vector
 *  option (`--run`, `--athlete`, `--sweep`, ...) go on eating the arguments after it, so
 *  `report COURSE --run a.csv FLIGHT.igc` read the flight as a second run. Repeat the flag
 *  for more (a delimited option like `--convergence 8,16` still splits its one value). */
void one_value_per_flag(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    if (!opt->get_positional()) opt->allow_extra_args(false);
  }
  for (CLI::App* sub : app.get_subcommands({})) one_value_per_flag(*sub);
}

/** The command that `argv` names: its first word that is not a flag (the top level's options are
 *  flags without values), or "" when there is none (`optiline --help`, `--version`). */
std::string named_command(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return "";
}

}  // namespace

int register_command(CommandSpec spec) {
  registry().push_back(std::move(spec));
  return 0;
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    if (std::fflush(stdout) != 0) throw core::OutputError("cannot write to standard output");
    return;
  }
  core::write_file_atomic(path, text);
}

}  // namespace optiline::cli

int main(int argc, char** argv) {
  using optiline::core::ExitCode;
  namespace cli = optiline::cli;
  CLI::App app{"optiline " OPTILINE_VERSION
               ": minimum-time ski lines and XC flight scoring, with plates and reports"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "optiline " OPTILINE_VERSION);
  bool fsync_outputs = false;
  app.add_flag("--fsync", fsync_outputs,
               "fsync every output file before renaming it into place (for outputs that must "
               "survive a power loss; a kill never leaves a partial file either way)");
  auto specs = cli::registry();
  std::stable_sort(specs.begin(), specs.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  // Only the command named gets its options (all of them, with no command or an unknown one, for
  // the top-level help and errors): building every command's ~400 options was a third of the
  // instructions of a start-up, for options never parsed.
  const std::string command = cli::named_command(argc, argv);
  const bool named = std::any_of(specs.begin(), specs.end(),
                                 [&](const auto& spec) { return spec.name == command; });
  std::vector<std::pair<CLI::App*, cli::CommandRun>> runs;
  for (auto& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    if (!named || spec.name == command) runs.emplace_back(sub, spec.configure(*sub));
  }
  cli::one_value_per_flag(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : static_cast<int>(ExitCode::kInputError);
  }
  optiline::core::set_durable_writes(fsync_outputs);
  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) return run();
    }
    return static_cast<int>(ExitCode::kInputError);
  } catch (const optiline::core::InputError& e) {
    std::fprintf(stderr, "optiline: error: %s\n", e.what());
    return static_cast<int>(ExitCode::kInputError);
  } catch (const optiline::core::DeviceError& e) {
    std::fprintf(stderr, "optiline: device error: %s\n", e.what());
    return static_cast<int>(ExitCode::kDeviceError);
  } catch (const optiline::core::OutputError& e) {
    std::fprintf(stderr, "optiline: output error: %s\n", e.what());
    return static_cast<int>(ExitCode::kOutputError);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "optiline: error: out of memory\n");
    return static_cast<int>(ExitCode::kInternal);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "optiline: internal error: %s\n", e.what());
    return static_cast<int>(ExitCode::kInternal);
  }
}
