# Host tests of the basic kernels: every kernel against the reference ops, bit for bit.
# They run the kernels on threads through the host runtime (rt_host); while that does not
# exist, a test double of the cluster calls (rt_stub.cc) stands in.
add_executable(bk_kernels_test conv_test.cc pool_test.cc eltwise_test.cc linear_test.cc
                               global_avgpool_test.cc conv8_test.cc pool8_test.cc
                               eltwise8_test.cc softmax8_test.cc linear8_test.cc int8_ref_test.cc
                               harness.cc)
target_include_directories(bk_kernels_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bk_kernels_test PRIVATE bk_host at_ref_ops GTest::gtest_main
                                              Threads::Threads)
if(TARGET rt_host)
  target_link_libraries(bk_kernels_test PRIVATE rt_host)
else()
  target_sources(bk_kernels_test PRIVATE rt_stub.cc)
endif()
at_warnings(bk_kernels_test)
gtest_discover_tests(bk_kernels_test DISCOVERY_TIMEOUT 30)

# The emulator subset (tests/guest/kernels/kernels_check.c): natively against the host
# runtime, and as a GAP8 ELF on gap8-emu when both the guest build and the emulator exist.
set(BK_GUEST_SRC ${CMAKE_SOURCE_DIR}/tests/guest/kernels)
if(TARGET rt_host)
  add_executable(bk_kernels_check_host ${BK_GUEST_SRC}/kernels_check.c)
  target_link_libraries(bk_kernels_check_host PRIVATE bk_host rt_host)
  at_warnings(bk_kernels_check_host)
  add_test(NAME bk_kernels_check_host COMMAND bk_kernels_check_host)
  add_executable(bk_kernels8_check_host ${BK_GUEST_SRC}/kernels8_check.c)
  target_link_libraries(bk_kernels8_check_host PRIVATE bk_host rt_host)
  at_warnings(bk_kernels8_check_host)
  add_test(NAME bk_kernels8_check_host COMMAND bk_kernels8_check_host)
endif()
if(TARGET gap8-emu AND GAP8_GUEST_ENABLED)
  add_test(NAME bk_kernels_check_emu
           COMMAND gap8-emu -q ${GAP8_GUEST_DIR}/tests/guest/kernels/bk_kernels_check.elf)
  add_test(NAME bk_kernels8_check_emu
           COMMAND gap8-emu -q ${GAP8_GUEST_DIR}/tests/guest/kernels/bk_kernels8_check.elf)
  # Two DroNet layers on the emulator; fails when an int32 3x3 row misses its target.
  add_test(NAME bk_bench_conv_quick_emu
           COMMAND gap8-emu -q ${GAP8_GUEST_DIR}/tests/guest/kernels/bk_bench_conv_quick.elf)
  set_tests_properties(bk_bench_conv_quick_emu PROPERTIES LABELS slow TIMEOUT 300)
  # int8: fails when a 3x3 row misses 1.8 / 13 MAC/cycle or pointwise 11 on 8 cores.
  add_test(NAME bk_bench8_conv_quick_emu
           COMMAND gap8-emu -q ${GAP8_GUEST_DIR}/tests/guest/kernels/bk_bench8_conv_quick.elf)
  set_tests_properties(bk_bench8_conv_quick_emu PROPERTIES LABELS slow TIMEOUT 300)
endif()
