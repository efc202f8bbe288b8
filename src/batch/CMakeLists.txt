# Batch work: input expansion (files, folders, manifests), shards, content hashes, the forked
# worker pool, summaries and their index, ski sweeps. Engines stay unaware of it; the CLI
# (src/cli/batch_*.cpp) drives it.
find_library(CSV_LIBRARY NAMES csv REQUIRED)
find_path(CSV_INCLUDE_DIR NAMES csv.h REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
optiline_module(batch DEPS optiline_core optiline_model optiline_ski optiline_templating
  SYSTEM_DEPS PkgConfig::NETTLE ${CSV_LIBRARY} kainjow::mustache)
target_include_directories(optiline_batch SYSTEM PRIVATE "${CSV_INCLUDE_DIR}")
