# tests/report: `testbed report` on small configurations, through the real program: every check it
# lists ran, every image it embeds decodes, results.json's counts match the page's; the page in
# headless Chromium (its #selftest drives the viewers; no console message, no request); a scene
# whose reference is skewed and a plug-in wrong on purpose make it exit 1 with the failures at the
# top; --baseline lists exactly the differences edited into an earlier results.json.
if(TARGET testbed)
  add_library(report_wrong_plugin MODULE wrong_plugin.c)
  set_target_properties(report_wrong_plugin PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} C_STANDARD 90 C_VISIBILITY_PRESET hidden
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
  add_executable(report_tests report_test.cpp)
  target_link_libraries(report_tests PRIVATE fw_scene nlohmann_json::nlohmann_json GTest::gtest_main testbed_warnings)
  target_compile_definitions(report_tests PRIVATE TESTBED_PROGRAM="$<TARGET_FILE:testbed>"
    WRONG_PLUGIN="$<TARGET_FILE:report_wrong_plugin>" SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
  add_dependencies(report_tests testbed report_wrong_plugin)
  gtest_discover_tests(report_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 300)
endif()
