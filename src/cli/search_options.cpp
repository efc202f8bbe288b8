// The XC search limits shared by `optiline xc` and `optiline batch xc` (command.hpp).
#include "cli/command.hpp"

namespace optiline::cli {

void add_search_limit_options(CLI::App& app, xc::ScoreOptions& options) {
  app.add_option("--max-time", options.max_time_s, "stop a search after S seconds (status limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-memory", options.max_memory_mb,
                 "stop a search when its queue would pass this many MiB (status limit; 0: none)")
      ->default_str("1024");
  app.add_option("--max-nodes", options.max_nodes,
                 "stop a search after N expanded nodes (status limit)")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace optiline::cli
