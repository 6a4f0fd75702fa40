# The report layer: unit tests, the seed answers against docs/seed-errata.md, and the page
# in a real browser (ctest -L browser).
robosim_test_files(_report .)
robosim_test(report_tests SOURCES ${_report} LIBS robosim_report robosim_scenarios)

# The browser test: four real runs (one with a failed check) rendered small into
# build/report_fixture/, their index.html and one report.html written by build/tools/report (and one
# the scenario binary wrote, planar2r_circle's, through its staging folder), then
# opened in Debian's headless Chromium by puppeteer-core (tests/report/browser, `npm ci`).
set(_browser ${CMAKE_CURRENT_SOURCE_DIR}/browser)
set(_fixture ${PROJECT_BINARY_DIR}/report_fixture)
add_test(NAME report_browser_fixture
  COMMAND bash ${_browser}/make_fixture.sh ${PROJECT_BINARY_DIR} ${_fixture}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# COST: started early (the browser test takes ~30 s, mostly one core), so that it overlaps the suite
# instead of ending it alone.
set_tests_properties(report_browser_fixture PROPERTIES
  FIXTURES_SETUP report_pages LABELS browser TIMEOUT 120 COST 9500)
find_program(ROBOSIM_NODE node)
if(NOT ROBOSIM_NODE)
  set(ROBOSIM_NODE node)  # the test then fails saying so; scripts/install-deps.sh installs nodejs
endif()
add_test(NAME report_browser
  COMMAND ${ROBOSIM_NODE} ${_browser}/report_test.mjs
          --screenshot ${PROJECT_BINARY_DIR}/report_screenshot.png
          --plots-screenshot ${PROJECT_BINARY_DIR}/report_plots_screenshot.png
          --profile ${PROJECT_BINARY_DIR}/report_browser_profile
          --expect-failed mass_pulley_pid
          ${_fixture}/index.html ${_fixture}/mass_pulley_pid/report.html ${_fixture}/planar2r_circle/report.html
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser PROPERTIES
  FIXTURES_REQUIRED report_pages LABELS browser TIMEOUT 120 COST 9400)
# The sanitizer build's options (LeakSanitizer's suppressions) reach the runs the fixture starts.
if(ROBOSIM_TEST_ENVIRONMENT)
  set_tests_properties(report_browser_fixture report_browser PROPERTIES ENVIRONMENT "${ROBOSIM_TEST_ENVIRONMENT}")
endif()
