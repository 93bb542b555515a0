# The report rendered in a browser (issues 5 and 6): synthetic sweeps written in the real formats
# (regular: report_fixture; focused_impact: transient_fixture.py), `twinflume report`, the numbers
# the focused_impact fixture built in checked on its page, and headless-Chromium screenshots that
# must show real pages.
add_executable(report_fixture report_fixture.cpp)
target_link_libraries(report_fixture PRIVATE tf_runner)
target_compile_definitions(report_fixture PRIVATE TWINFLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME report.render_in_chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_report.sh $<TARGET_FILE:report_fixture> $<TARGET_FILE:twinflume>)
set_tests_properties(report.render_in_chromium PROPERTIES LABELS "unit;quick" SKIP_RETURN_CODE 77 TIMEOUT 300)

add_test(NAME report.scene_reader
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene_reader_test.py ${PROJECT_SOURCE_DIR}/reports)
set_tests_properties(report.scene_reader PROPERTIES LABELS "unit;quick")

add_test(NAME report.mesh_census
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mesh_census_test.py ${PROJECT_SOURCE_DIR}/reports)
set_tests_properties(report.mesh_census PROPERTIES LABELS "unit;quick")
