# Batch work: inputs, shards, hashes, the worker pool (unit) and `optiline batch` end to end.
optiline_test(batch_unit_test LABELS unit SOURCES batch_unit_test.cpp DEPS optiline_batch)
optiline_test(batch_cli_test NEEDS_CLI LABELS regression SOURCES batch_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
