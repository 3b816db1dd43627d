# Tests of the design-space exploration (autotiler/explore) and of `autotiler explore`.
find_package(ZLIB)

# The explore subcommand alone (cmd_explore.cc + the CLI's argument parser), so these tests
# do not depend on the rest of the CLI.
set(explore_cli_sources ${PROJECT_SOURCE_DIR}/autotiler/cli/cmd_explore.cc
  ${PROJECT_SOURCE_DIR}/autotiler/cli/args.cc ${PROJECT_SOURCE_DIR}/autotiler/cli/common.cc)
add_executable(at_explore_cli explore_cli_main.cc ${explore_cli_sources})
target_include_directories(at_explore_cli PRIVATE ${PROJECT_SOURCE_DIR}/autotiler)
target_link_libraries(at_explore_cli PRIVATE at_explore_flow at_front at_front_onnx)
at_warnings(at_explore_cli)

add_executable(explore_test
  explore_model_test.cc
  explore_report_test.cc
  explore_cli_test.cc
  explore_flow_test.cc
  explore_int8_test.cc
  ${explore_cli_sources})
target_include_directories(explore_test PRIVATE ${PROJECT_SOURCE_DIR}/autotiler)
target_link_libraries(explore_test PRIVATE at_explore_flow at_front at_front_onnx at_quant at_test_quantize yaml-cpp
  GTest::gtest_main)
target_compile_definitions(explore_test PRIVATE
  AT_EXPLORE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  AT_EXPLORE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  AT_EXPLORE_GRAPHS_DIR="${PROJECT_SOURCE_DIR}/graphs"
  AT_EXPLORE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
# The DroNet report test compiles and runs the graph on gap8-emu.
at_test_runs_the_flow(explore_test)
at_warnings(explore_test)
gtest_discover_tests(explore_test)

# Renders report.html in headless Chromium (per-chart boxes + full-page screenshot); skips
# without chromium. About 25 s: release configuration only (label slow).
add_executable(explore_browser_test explore_browser_test.cc)
target_link_libraries(explore_browser_test PRIVATE at_explore GTest::gtest_main)
if(ZLIB_FOUND)
  target_link_libraries(explore_browser_test PRIVATE ZLIB::ZLIB)
  target_compile_definitions(explore_browser_test PRIVATE AT_HAVE_ZLIB=1)
endif()
target_compile_definitions(explore_browser_test PRIVATE
  AT_EXPLORE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
at_warnings(explore_browser_test)
gtest_discover_tests(explore_browser_test PROPERTIES TIMEOUT 120 LABELS slow)
