# Fuzzing (issue: hardening). harness.cpp holds the entry points; the corpus test replays seeds
# and past crash inputs in every build; with -DOPTILINE_FUZZ=ON (clang) the libFuzzer programs
# fuzz_<target> are built too (.ci/fuzz runs each for a bounded time under ASan + UBSan).
add_library(optiline_fuzz_harness STATIC harness.cpp)
target_include_directories(optiline_fuzz_harness PUBLIC "${PROJECT_SOURCE_DIR}/tests" "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(optiline_fuzz_harness PUBLIC optiline_ski optiline_xc optiline_model PRIVATE optiline_warnings)

optiline_test(fuzz_corpus_test LABELS regression SOURCES corpus_test.cpp DEPS optiline_fuzz_harness)

if(OPTILINE_FUZZ)
  foreach(t igc course rules)
    add_executable(fuzz_${t} ${t}_fuzz.cpp)
    target_link_libraries(fuzz_${t} PRIVATE optiline_fuzz_harness)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  endforeach()
endif()
