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

# With the front end: DroNet from graphs/dronet.yaml (the bench reads it by default too).
if(TARGET at_front)
  set(at_dronet_yaml "${CMAKE_SOURCE_DIR}/graphs/dronet.yaml")
  add_executable(memory_dronet_yaml_test dronet_yaml_test.cc)
  target_link_libraries(memory_dronet_yaml_test PRIVATE at_memory at_front GTest::gtest_main)
  target_compile_definitions(memory_dronet_yaml_test PRIVATE AT_DRONET_YAML="${at_dronet_yaml}")
  at_warnings(memory_dronet_yaml_test)
  gtest_discover_tests(memory_dronet_yaml_test)
  target_link_libraries(memory_bench PRIVATE at_front)
  target_compile_definitions(memory_bench PRIVATE AT_HAVE_FRONT)
endif()
