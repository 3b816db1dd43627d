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

add_executable(memory_concat_placement_test concat_placement_test.cc)
target_link_libraries(memory_concat_placement_test PRIVATE at_memory GTest::gtest_main)
at_warnings(memory_concat_placement_test)
gtest_discover_tests(memory_concat_placement_test)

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

# Plans through the whole flow (build + run generated code): DroNet with every planner and
# with weight streaming, random graphs with tiny weight chunks. Host runs are fast; emulator
# runs carry the slow label.
if(TARGET at_flow AND TARGET at_test_random_graph)
  add_executable(memory_streaming_test streaming_flow_test.cc)
  target_link_libraries(memory_streaming_test PRIVATE at_flow at_front at_test_random_graph
                        GTest::gtest_main)
  target_compile_definitions(memory_streaming_test PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             AT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  at_test_runs_the_flow(memory_streaming_test)
  at_warnings(memory_streaming_test)
  # The benchmark of docs/bench-memory.md (frame cycles, L3 cycles hidden; not a test).
  add_executable(memory_stream_bench stream_bench.cc)
  target_link_libraries(memory_stream_bench PRIVATE at_flow at_front)
  target_compile_definitions(memory_stream_bench PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(memory_stream_bench rt_host bk_host)
  at_warnings(memory_stream_bench)
  foreach(v two_stack one_stack_stream offset two_stack_stream offset_stream_256k)
    add_test(NAME memory.dronet.host.${v} COMMAND memory_streaming_test
             --gtest_filter=Memory/DroNetPlans.Host/${v})
  endforeach()
  # one_stack_stream needs more L2 than the GAP8 program's heap: host only.
  foreach(v two_stack offset two_stack_stream offset_stream_256k)
    add_test(NAME memory.dronet.emu.${v} COMMAND memory_streaming_test
             --gtest_filter=Memory/DroNetPlans.Emu/${v})
    set_tests_properties(memory.dronet.emu.${v} PROPERTIES LABELS slow)
  endforeach()
  add_test(NAME memory.streaming.codegen COMMAND memory_streaming_test
           --gtest_filter=StreamingCodegen.*)
  add_test(NAME memory.streaming.random.host COMMAND memory_streaming_test
           --gtest_filter=StreamingRandom.Host)
  add_test(NAME memory.streaming.random.emu COMMAND memory_streaming_test
           --gtest_filter=StreamingRandom.Emu)
  set_tests_properties(memory.streaming.random.emu PROPERTIES LABELS slow)
  add_test(NAME memory.streaming.linear COMMAND memory_streaming_test
           --gtest_filter=StreamingLinear.*)
endif()

# `autotiler plan` and the memory flags (in memory, through cli::run_main).
if(TARGET at_cli)
  add_executable(memory_cli_plan_test cli_plan_test.cc)
  target_link_libraries(memory_cli_plan_test PRIVATE at_cli GTest::gtest_main)
  target_compile_definitions(memory_cli_plan_test PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  at_warnings(memory_cli_plan_test)
  gtest_discover_tests(memory_cli_plan_test)
endif()

add_executable(memory_l3_image_test l3_image_test.cc)
target_link_libraries(memory_l3_image_test PRIVATE at_memory GTest::gtest_main)
at_warnings(memory_l3_image_test)
gtest_discover_tests(memory_l3_image_test)
