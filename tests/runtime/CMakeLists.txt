# Tests of the target runtime: the host backend (rt_host) directly, the shared programs
# built natively, and, when the emulator target exists, the same programs as GAP8 ELFs on
# gap8-emu and the plain programs on qemu-riscv32 as well.
set(RT_GUEST_SRC ${CMAKE_SOURCE_DIR}/tests/guest/runtime)

# Shared programs compiled natively against the host backend.
foreach(p hello reduce fork dma l3)
  add_executable(rt_host_${p} ${RT_GUEST_SRC}/${p}.c)
  target_link_libraries(rt_host_${p} PRIVATE rt_host)
  at_warnings(rt_host_${p})
endforeach()

add_executable(rt_host_test rt_host_test.cc)
target_include_directories(rt_host_test PRIVATE ${CMAKE_SOURCE_DIR}/runtime/gap8/src)
target_link_libraries(rt_host_test PRIVATE rt_host GTest::gtest_main)
at_warnings(rt_host_test)
gtest_discover_tests(rt_host_test)

# The programs: natively always; on gap8-emu and qemu-riscv32 when they are there (the test
# skips with a message otherwise).
find_program(RT_QEMU_RISCV32 qemu-riscv32)
if(NOT RT_QEMU_RISCV32)
  set(RT_QEMU_RISCV32 "")
endif()
set(rt_emu "")
if(TARGET gap8-emu)
  set(rt_emu $<TARGET_FILE:gap8-emu>)
endif()
set(rt_guest_dir "")
if(GAP8_GUEST_ENABLED)
  set(rt_guest_dir ${GAP8_GUEST_DIR}/tests/guest/runtime)
endif()
add_executable(rt_programs_test rt_programs_test.cc)
target_link_libraries(rt_programs_test PRIVATE GTest::gtest_main)
target_compile_definitions(rt_programs_test PRIVATE
  RT_NATIVE_DIR="$<TARGET_FILE_DIR:rt_host_hello>"
  RT_GUEST_DIR="${rt_guest_dir}"
  RT_GAP8_EMU="${rt_emu}"
  RT_QEMU="${RT_QEMU_RISCV32}")
add_dependencies(rt_programs_test rt_host_hello rt_host_reduce rt_host_fork rt_host_dma rt_host_l3)
if(GAP8_GUEST_ENABLED)
  add_dependencies(rt_programs_test gap8_guest)
endif()
if(TARGET gap8-emu)
  add_dependencies(rt_programs_test gap8-emu)
endif()
at_warnings(rt_programs_test)
gtest_discover_tests(rt_programs_test)

# runtime/pmsis's camera and SPI: tests/guest/pmsis/devices.c natively and on gap8-emu.
add_executable(rt_host_pmsis_devices ${CMAKE_SOURCE_DIR}/tests/guest/pmsis/devices.c)
target_link_libraries(rt_host_pmsis_devices PRIVATE pmsis_host)
at_warnings(rt_host_pmsis_devices)
set(_pmsis_guest "")
if(GAP8_GUEST_ENABLED)
  set(_pmsis_guest ${GAP8_GUEST_DIR}/tests/guest/pmsis)
endif()
add_executable(pmsis_devices_test pmsis_devices_test.cc)
target_link_libraries(pmsis_devices_test PRIVATE GTest::gtest_main)
target_compile_definitions(pmsis_devices_test PRIVATE RT_GAP8_EMU="${rt_emu}"
  RT_PMSIS_GUEST_DIR="${_pmsis_guest}" RT_PMSIS_NATIVE="$<TARGET_FILE:rt_host_pmsis_devices>")
add_dependencies(pmsis_devices_test rt_host_pmsis_devices)
if(GAP8_GUEST_ENABLED)
  add_dependencies(pmsis_devices_test gap8_guest)
endif()
at_warnings(pmsis_devices_test)
gtest_discover_tests(pmsis_devices_test)
