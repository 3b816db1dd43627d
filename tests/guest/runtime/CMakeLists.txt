# Guest programs of the runtime tests (built by the GAP8 guest build; run by tests/runtime,
# which also builds the same sources natively against rt_host).
foreach(p hello reduce fork dma l3 costs overflow)
  gap8_add_executable(rt_${p} SOURCES ${p}.c)
endforeach()

# Plain RV32IM programs for the qemu-riscv32 / gap8-emu cross-check (tests/runtime).
foreach(p sort crc32 matmul interp libc)
  gap8_add_executable(plain_${p} PLAIN SOURCES plain/${p}.c)
endforeach()
