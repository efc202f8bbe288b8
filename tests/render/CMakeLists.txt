# Renderer tests: units, layering, golden images of every plate kind (from committed result
# JSON in data/, never a solver), SVG structure. Tolerances: tolerances.json.
optiline_test(render_test LABELS unit SOURCES render_test.cpp
              DEPS optiline_render optiline_report PkgConfig::OSMESA)
optiline_test(render_layering_test LABELS unit SOURCES layering_test.cpp DEPS optiline_core)
optiline_test(render_golden_test LABELS golden SOURCES golden_test.cpp
              DEPS optiline_render optiline_report)

# Re-blessing goldens is explicit and never happens under CI (bless.cmake refuses).
add_custom_target(bless-goldens
  COMMAND ${CMAKE_COMMAND} -DTEST_BINARY=$<TARGET_FILE:render_golden_test>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/bless.cmake"
  DEPENDS render_golden_test
  COMMENT "Re-blessing golden images in tests/render/goldens (review the diff before committing)"
  USES_TERMINAL)
optiline_test(render_label_layout_test LABELS unit SOURCES label_layout_test.cpp
              DEPS optiline_render optiline_report)
optiline_test(render_terrain_map_test LABELS unit SOURCES terrain_map_test.cpp DEPS optiline_render)
