# Foundation tests: front end (parser, verifier, bad-graph corpus), reference executor, the
# DroNet reference run on the release data (skipped when ../shared is absent), the CLI, the
# JSON output; the structure of the source tree.
set(AT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)

add_executable(test_foundation
  parse_test.cc
  bad_graphs_test.cc
  stats_test.cc
  ref_ops_test.cc
  executor_test.cc
  weights_input_test.cc
  dronet_test.cc
  cli_test.cc
  cli_messages_test.cc
  json_test.cc)
target_link_libraries(test_foundation PRIVATE at_cli at_test_cli at_front at_ref at_json
  GTest::gtest_main)
target_compile_definitions(test_foundation PRIVATE
  AT_GRAPHS_DIR="${CMAKE_SOURCE_DIR}/graphs"
  AT_SHARED_DIR="${AT_SHARED_DIR}")
at_warnings(test_foundation)
gtest_discover_tests(test_foundation)

# Structure: the rules of the op table and the emulator's address table, checked on the
# source tree itself.
add_executable(test_structure structure_scan.cc structure_test.cc)
target_link_libraries(test_structure PRIVATE GTest::gtest_main)
target_compile_definitions(test_structure PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
at_warnings(test_structure)
# GCC 12's <regex> trips -Wmaybe-uninitialized inside std::function at -O1 with the
# sanitizers (a false positive in the library header, not in the scanner).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(structure_scan.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
gtest_discover_tests(test_structure)

# Benchmark (not a test): front end and reference executor speed on DroNet.
find_package(benchmark REQUIRED)
add_executable(bench_foundation bench_foundation.cc)
target_link_libraries(bench_foundation PRIVATE at_front at_ref benchmark::benchmark)
target_compile_definitions(bench_foundation PRIVATE AT_GRAPHS_DIR="${CMAKE_SOURCE_DIR}/graphs")
at_warnings(bench_foundation)
