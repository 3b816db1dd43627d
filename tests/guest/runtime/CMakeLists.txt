# Guest programs of the runtime tests (built by the GAP8 guest build; run by tests/runtime).
gap8_add_executable(rt_hello SOURCES hello.c)
gap8_add_executable(rt_reduce SOURCES reduce.c)

# Plain RV32IM programs for the qemu-riscv32 / gap8-emu cross-check (tests/runtime).
foreach(p sort crc32 matmul interp libc)
  gap8_add_executable(plain_${p} PLAIN SOURCES plain/${p}.c)
endforeach()
