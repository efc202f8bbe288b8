# Coaching tests (src/coach/README.md): athletes' runs read, timed and split against the optimal
# line, on runs made independently of the engine. The ski tests' course helpers are shared.
optiline_test(coach_unit_test LABELS unit
  SOURCES run_test.cpp run_split_test.cpp run_compare_test.cpp ../ski/ski_test_support.cpp
  DEPS optiline_coach optiline_examples)
optiline_test(coach_run_formats_test LABELS unit
  SOURCES run_formats_test.cpp ../ski/ski_test_support.cpp
  DEPS optiline_coach optiline_examples)
