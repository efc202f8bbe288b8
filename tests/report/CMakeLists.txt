# Report tests: HTML writer (escaping, determinism, dates, templates), the report/demo/diff
# commands, and a real headless-Chromium check of the written report.
optiline_test(report_test LABELS unit SOURCES report_test.cpp DEPS optiline_report optiline_render)
optiline_test(report_cli_test NEEDS_CLI LABELS regression SOURCES report_cli_test.cpp
              DEPS optiline_report optiline_render)
optiline_test(report_values_test NEEDS_CLI LABELS regression SOURCES report_values_test.cpp
              DEPS optiline_core)
optiline_test(report_demo_test NEEDS_CLI LABELS slow SOURCES report_demo_test.cpp
              DEPS optiline_report optiline_render)
optiline_test(report_browser_test LABELS browser SOURCES browser_test.cpp
              DEPS optiline_report optiline_render)
# Every kind of page at phone, tablet and desktop widths (one Chromium launch per page).
optiline_test(report_pages_test NEEDS_CLI LABELS browser SOURCES pages_test.cpp
              DEPS optiline_report optiline_render)
# report --pdf against the HTML, read back with pdftotext.
optiline_test(report_pdf_test NEEDS_CLI LABELS regression SOURCES pdf_test.cpp
              DEPS optiline_report optiline_render)
