# Writes tests/render/goldens/*.png from the current renderer. Refuses under CI: goldens change
# only by a person who looked at the new images.
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "")
  message(FATAL_ERROR "bless-goldens refuses to run under CI (CI=$ENV{CI}); bless locally and commit the reviewed images")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env OPTILINE_BLESS_GOLDENS=1 "${TEST_BINARY}"
                        --gtest_filter=Cases/Golden.*
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "blessing failed (${rc})")
endif()
