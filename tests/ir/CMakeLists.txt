# IR tests: the tensor files (.npy), the graph format's new ops and attributes, the graph
# writer's round trip, the float and Fixed16 references of every op against independent
# implementations.
add_executable(test_ir npy_test.cc)
target_link_libraries(test_ir PRIVATE at_data GTest::gtest_main)
at_warnings(test_ir)
gtest_discover_tests(test_ir)
