# Guest programs of the emulator tests (guest build): ISA checks, timing micro-benchmarks,
# device checks, and the speed-benchmark workloads. Self-contained: own start-up (crt0.S)
# and linker script (isa.ld); they do not use the runtime library. The host tests in
# tests/emu run them from ${GAP8_GUEST_DIR}/tests/guest/isa/.
set(ISA_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(isa_program name)
  add_executable(${name} ${ISA_DIR}/crt0.S ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${ISA_DIR}/isa.ld)
  # -mno-relax also for the assembler, so that .balign in timing bodies holds.
  target_compile_options(${name} PRIVATE -O2 -mno-relax)
  target_link_options(${name} PRIVATE -nostdlib -T${ISA_DIR}/isa.ld -Wl,--no-warn-rwx-segments)
  at_warnings(${name})
endfunction()

isa_program(isa_rv32 isa_rv32.c)
isa_program(isa_xpulp isa_xpulp.c)
isa_program(timing_core timing_core.c)
isa_program(timing_cluster timing_cluster.c)
isa_program(timing_icache timing_icache.c)
isa_program(udma udma.c)
isa_program(bench_cluster bench_cluster.c)

# The plain RV32IM workload, also run by qemu-riscv32 (no CSRs, no devices).
add_executable(bench_rv32 bench_start.S bench_rv32.c)
set_target_properties(bench_rv32 PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${ISA_DIR}/bench.ld)
target_compile_options(bench_rv32 PRIVATE -O2 -march=rv32im -mabi=ilp32)
target_link_options(bench_rv32 PRIVATE -march=rv32im -mabi=ilp32 -nostdlib -T${ISA_DIR}/bench.ld
                    -Wl,--no-warn-rwx-segments)
at_warnings(bench_rv32)
