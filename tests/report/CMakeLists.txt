# report/: `vsgrasp report` on a small bench folder that the real `vsgrasp run` fills (make_bench_fixture.py,
# about 2 × 2 × 2 episodes): its bad-input refusals, and its page in headless Chromium (page_check.py) with
# the faults the check must catch. Debian's interpreter (Python_EXECUTABLE) has jinja2 and selenium.
if(NOT TARGET vsgrasp_program OR NOT VSGRASP_PYTHON)
  return()
endif()
set(report_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "VSGRASP_CLI=$<TARGET_FILE:vsgrasp_program>"
    "VSGRASP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
set(pytest ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider)
add_test(NAME Report.RefusesBadBenchFoldersAndNamesMissingPackages
         COMMAND ${pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_input.py WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME Report.PageLoadsCleanlyInHeadlessChromium
         COMMAND ${pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_page.py WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(Report.RefusesBadBenchFoldersAndNamesMissingPackages Report.PageLoadsCleanlyInHeadlessChromium
                     PROPERTIES LABELS slow ENVIRONMENT "${report_env}" TIMEOUT 900)
# without Chromium, chromium-driver or selenium the browser test says so and counts as skipped, not passed
set_tests_properties(Report.PageLoadsCleanlyInHeadlessChromium PROPERTIES SKIP_REGULAR_EXPRESSION "no headless browser:")
