#pragma once
/** Subcommand registry: each src/cli/<name>_command.cpp registers one subcommand at static
 *  initialisation; main() builds the CLI11 parser from the registry. Only src/cli catches
 *  exceptions and turns them into exit codes (core/errors.hpp). */
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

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

}  // namespace optiline::cli
