# IR tests: the tensor files (.npy), the graph format's new ops and attributes, the graph
# writer's round trip, the float and Fixed16 references of every op against independent
# implementations; the outputs as .npy files.
add_executable(test_ir npy_test.cc write_graph_test.cc ops_ref_test.cc ir_cli_test.cc
  save_outputs_test.cc
  random_ir_graph.cc)
target_link_libraries(test_ir PRIVATE at_cli at_test_cli at_data at_front at_ops at_ref GTest::gtest_main)
target_compile_definitions(test_ir PRIVATE AT_GRAPHS_DIR="${CMAKE_SOURCE_DIR}/graphs")
at_warnings(test_ir)
gtest_discover_tests(test_ir)
