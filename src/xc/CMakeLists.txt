# XC scoring: IGC input, rule sets (embedded JSON data), box tree, solvers, scorer facade.
file(GLOB xc_rule_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rules/*.json")
optiline_embed(optiline_rules NAME rules FILES ${xc_rule_files})
optiline_module(xc DEPS optiline_core optiline_model optiline_geo optiline_rules optiline_terrain)
