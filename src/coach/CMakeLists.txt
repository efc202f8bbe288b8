# The coaching analysis (src/coach/README.md): athletes' runs read, timed and compared with the
# optimal line. It uses the ski engine, which never includes it (tests/render/layering_test.cpp).
optiline_module(coach DEPS optiline_core optiline_model optiline_ski
  SYSTEM_DEPS NLopt::nlopt PkgConfig::PUGIXML)
