optiline_module(ski DEPS optiline_core optiline_model optiline_cl optiline_examples optiline_terrain
  SYSTEM_DEPS NLopt::nlopt GeographicLib::GeographicLib PkgConfig::PUGIXML)
# sqrt() without the errno side path and comparisons that may be speculated, so the DP's
# predecessor loops if-convert and vectorise. Neither flag changes a computed value (no
# reassociation): only errno and floating-point exception flags are given up. No contraction into
# FMA either (g++ contracts in C++ whenever FMA is available), so the vectorised loops, their AVX2
# clones and closed_evaluate() stay bit-identical.
# One translation unit per file (not a unity batch): dp.cpp's AVX2 clones and the files' own
# file-local constants stay apart.
set_target_properties(optiline_ski PROPERTIES UNITY_BUILD OFF)
target_compile_options(optiline_ski PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
