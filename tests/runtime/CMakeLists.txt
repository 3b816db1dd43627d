# Tests of the target runtime: the host backend (rt_host) directly, the shared programs
# built natively, and, when the emulator target exists, the same programs as GAP8 ELFs on
# gap8-emu and the plain programs on qemu-riscv32 as well.
set(RT_GUEST_SRC ${CMAKE_SOURCE_DIR}/tests/guest/runtime)

# Shared programs compiled natively against the host backend.
foreach(p hello reduce)
  add_executable(rt_host_${p} ${RT_GUEST_SRC}/${p}.c)
  target_link_libraries(rt_host_${p} PRIVATE rt_host)
  at_warnings(rt_host_${p})
endforeach()
