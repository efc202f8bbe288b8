# Data generators for examples and tests (never part of an engine): simulated athlete runs.
optiline_module(sim DEPS optiline_core optiline_ski SYSTEM_DEPS PkgConfig::PUGIXML)
