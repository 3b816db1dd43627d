# Tests of the tiling search, the C emitter and the flow.
set(AT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)

# Fast unit tests: tiling, codegen (golden files of generated/dronet/).
add_executable(test_autotiler tiling_test.cc codegen_test.cc file_writer_test.cc op_table_test.cc
  layer_table_test.cc)
target_link_libraries(test_autotiler PRIVATE at_flow at_front GTest::gtest_main)
target_compile_definitions(test_autotiler PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
at_warnings(test_autotiler)
gtest_discover_tests(test_autotiler)

# End-to-end runs (build + run generated code): DroNet on the release data, random graphs.
add_library(at_test_random_graph STATIC random_graph.cc)
target_link_libraries(at_test_random_graph PUBLIC rt_api)
at_warnings(at_test_random_graph)

function(at_flow_test name cases_host cases_emu)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE at_flow at_front at_test_random_graph GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    AT_SHARED_DIR="${AT_SHARED_DIR}" AT_PROPERTY_HOST_CASES=${cases_host}
    AT_PROPERTY_EMU_CASES=${cases_emu})
  at_test_runs_the_flow(${name})
  at_warnings(${name})
endfunction()

# The runner: command lines, and a small program built and run on both targets.
at_flow_test(test_autotiler_runner 0 0 runner_test.cc)
gtest_discover_tests(test_autotiler_runner)

at_flow_test(test_autotiler_measure 0 0 measure_test.cc)
add_test(NAME autotiler.calibration_graphs COMMAND test_autotiler_measure
         --gtest_filter=Calibration.*)
add_test(NAME autotiler.measure.emu COMMAND test_autotiler_measure --gtest_filter=Measure.*)
set_tests_properties(autotiler.measure.emu PROPERTIES LABELS slow)

at_flow_test(test_autotiler_dronet 0 0 dronet_e2e_test.cc)
add_test(NAME autotiler.dronet.host COMMAND test_autotiler_dronet
         --gtest_filter=DroNet.ReleaseChecksumsOnTheHost)
add_test(NAME autotiler.dronet.emu COMMAND test_autotiler_dronet
         --gtest_filter=DroNet.ReleaseChecksumsOnTheEmulator)
set_tests_properties(autotiler.dronet.emu PROPERTIES LABELS slow)

# 100 random graphs on the host and 20 on the emulator (slow); a short host run of 8 for
# the sanitizer configuration, which skips slow tests.
at_flow_test(test_autotiler_property 100 20 property_test.cc)
add_test(NAME autotiler.property.host COMMAND test_autotiler_property
         --gtest_filter=Property.RandomGraphsOnTheHost)
add_test(NAME autotiler.property.emu COMMAND test_autotiler_property
         --gtest_filter=Property.RandomGraphsOnTheEmulator)
set_tests_properties(autotiler.property.host autotiler.property.emu PROPERTIES LABELS slow COST 500)
at_flow_test(test_autotiler_property_quick 8 0 property_test.cc)
add_test(NAME autotiler.property.quick COMMAND test_autotiler_property_quick
         --gtest_filter=Property.RandomGraphsOnTheHost)

# The checked-in generated DroNet builds natively (it also builds for GAP8 in the guest tree,
# tests/guest/autotiler).
set(_gen ${CMAKE_SOURCE_DIR}/generated/dronet)
if(EXISTS ${_gen}/dronet.c)
  add_executable(generated_dronet_host ${_gen}/dronet.c ${_gen}/main.c)
  target_include_directories(generated_dronet_host PRIVATE ${_gen})
  target_link_libraries(generated_dronet_host PRIVATE bk_host rt_host)
  set_target_properties(generated_dronet_host PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  at_warnings(generated_dronet_host)
endif()

# Compile-time benchmark (tile + plan + emit): DroNet and synthetic chains up to 200 nodes.
add_executable(bench_autotiler_compile compile_bench.cc)
target_link_libraries(bench_autotiler_compile PRIVATE at_flow at_front)
target_compile_definitions(bench_autotiler_compile PRIVATE AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
at_warnings(bench_autotiler_compile)

# global_avg_pool end to end (the op added as one file and one table row).
at_flow_test(test_autotiler_global_avg_pool 0 0 global_avg_pool_test.cc)
gtest_discover_tests(test_autotiler_global_avg_pool)

# concat by placement end to end (views in L2, copies of what cannot be placed).
at_flow_test(test_autotiler_concat 0 0 concat_test.cc)
gtest_discover_tests(test_autotiler_concat)

# A conv + max-pool over more input channels than L1 holds at once, tiled over K_in.
at_flow_test(test_autotiler_kin_pool 0 0 kin_pool_test.cc)
gtest_discover_tests(test_autotiler_kin_pool)

at_flow_test(test_autotiler_hostile_names 0 0 hostile_names_test.cc)
gtest_discover_tests(test_autotiler_hostile_names)

# The PMSIS variant (--api pmsis): vendor headers, both targets against the runtime API,
# generate's output from any folder.
at_flow_test(test_autotiler_pmsis 0 0 pmsis_test.cc)
target_compile_definitions(test_autotiler_pmsis PRIVATE AT_AUTOTILER="$<TARGET_FILE:autotiler>"
  AT_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(test_autotiler_pmsis autotiler)
gtest_discover_tests(test_autotiler_pmsis)

# The cost model's error per node against gap8-emu, within 15%: DroNet and a seeded spread
# of conv shapes outside it (slow: 28 emulator runs).
at_flow_test(test_autotiler_cost_model 0 0 cost_model_error_test.cc)
target_link_libraries(test_autotiler_cost_model PRIVATE at_front)
add_test(NAME autotiler.cost_model.dronet COMMAND test_autotiler_cost_model
         --gtest_filter=CostModelError.Dronet*)
add_test(NAME autotiler.cost_model.spread COMMAND test_autotiler_cost_model
         --gtest_filter=CostModelError.Spread*)
set_tests_properties(autotiler.cost_model.spread PROPERTIES LABELS slow)

# run --input/--save against ref --input/--save (the CLI; DroNet v1 on both targets).
at_flow_test(test_autotiler_run_save 0 0 cli_run_save_test.cc)
target_link_libraries(test_autotiler_run_save PRIVATE at_cli at_test_cli at_data onnx_proto
  protobuf::libprotobuf)
add_test(NAME autotiler.run_save COMMAND test_autotiler_run_save
         --gtest_filter=-RunSave.DroNetOnTheEmulator)
add_test(NAME autotiler.run_save.emu COMMAND test_autotiler_run_save
         --gtest_filter=RunSave.DroNetOnTheEmulator)
set_tests_properties(autotiler.run_save.emu PROPERTIES LABELS slow)
