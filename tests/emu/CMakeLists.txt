# Host-side tests of the GAP8 emulator (runtime/emu). Guest ELFs come from the guest build
# (tests/guest/isa) in ${GAP8_GUEST_DIR}; tests that need one skip when it is absent.
add_executable(emu_tests
  emu_isa_table_test.cc
  emu_guest_test.cc
  emu_timing_test.cc
  emu_cli_test.cc
  emu_fault_test.cc
  emu_trace_test.cc
  emu_simd_test.cc
  emu_test_util.cc
  bus_test.cc
  camera_spi_test.cc
  cluster_ctrl_timer_test.cc
  cluster_dma_test.cc
  console_debug_test.cc
  event_unit_test.cc
  icache_test.cc
  memory_devices_test.cc
  pgm_test.cc
  udma_test.cc)
target_link_libraries(emu_tests PRIVATE gap8emu gap8_host_io GTest::gtest_main)
at_warnings(emu_tests)
# The command-line tests run the gap8-emu binary.
target_compile_definitions(emu_tests PRIVATE "GAP8_EMU_BIN=\"$<TARGET_FILE:gap8-emu>\"")
add_dependencies(emu_tests gap8-emu)
if(GAP8_GUEST_ENABLED)
  add_dependencies(emu_tests gap8_guest)
endif()
gtest_discover_tests(emu_tests
  PROPERTIES ENVIRONMENT "GAP8_GUEST_DIR=${GAP8_GUEST_DIR}"
  DISCOVERY_TIMEOUT 30)

# Speed benchmark (not a test): docs/bench-emulator.md.
add_executable(emu_bench emu_bench.cc)
target_link_libraries(emu_bench PRIVATE gap8emu)
target_compile_definitions(emu_bench PRIVATE "GAP8_GUEST_DIR_DEFAULT=\"${GAP8_GUEST_DIR}\"")
at_warnings(emu_bench)
