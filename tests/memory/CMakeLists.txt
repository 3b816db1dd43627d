# Memory planning tests: planners (unit + property), plan_memory, passes, DroNet figures.
add_executable(memory_planner_test planner_test.cc)
target_link_libraries(memory_planner_test PRIVATE at_memory GTest::gtest_main)
at_warnings(memory_planner_test)
gtest_discover_tests(memory_planner_test)

add_executable(memory_bench memory_bench.cc)
target_link_libraries(memory_bench PRIVATE at_memory)
at_warnings(memory_bench)

add_executable(memory_plan_test memory_plan_test.cc)
target_link_libraries(memory_plan_test PRIVATE at_memory GTest::gtest_main)
at_warnings(memory_plan_test)
gtest_discover_tests(memory_plan_test)
