# Data generators for examples and tests (never part of an engine): simulated athlete runs and
# simulated paraglider flights (IGC). Only the CLI and the tests use it (tests/render/layering_test);
# the runs are timed with the coach's re-timing of a line (src/coach).
optiline_module(sim DEPS optiline_core optiline_geo optiline_ski optiline_coach SYSTEM_DEPS PkgConfig::PUGIXML)
