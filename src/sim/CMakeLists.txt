# Data generators for examples and tests (never part of an engine): simulated athlete runs and
# simulated paraglider flights (IGC). Only the CLI and the tests use it (tests/render/layering_test).
optiline_module(sim DEPS optiline_core optiline_geo optiline_ski SYSTEM_DEPS PkgConfig::PUGIXML)
