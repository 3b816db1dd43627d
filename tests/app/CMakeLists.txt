# DroNet as an application: metrics, dataset walking, command rule, acquisition timing,
# SPI messages, CSV/progress output (unit, in memory); eval/stream through the CLI on a
# synthetic DroNet and, when ../shared is there, on the HiMax frames (skipped otherwise).
set(AT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)

add_executable(test_app
  metrics_test.cc
  dataset_test.cc
  control_test.cc
  acquisition_test.cc
  output_test.cc
  cli_app_test.cc)
target_link_libraries(test_app PRIVATE at_app at_cli at_front at_ref GTest::gtest_main)
target_compile_definitions(test_app PRIVATE
  AT_GRAPHS_DIR="${CMAKE_SOURCE_DIR}/graphs"
  AT_SHARED_DIR="${AT_SHARED_DIR}")
at_warnings(test_app)
gtest_discover_tests(test_app)
