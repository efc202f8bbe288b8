# Report model, templates and the HTML writer. Reads only src/model structs and render/ plates:
# never xc/, ski/, cl/ or geo/ (tests/render/layering_test.cpp checks it).
optiline_module(report DEPS optiline_core optiline_model optiline_render optiline_templating
                SYSTEM_DEPS kainjow::mustache)
