# runtime/gap8: the target runtime (guest build only). rt_gap8 implements rt/rt.h on the
# GAP8 registers; rt_plain is the start-up of plain RV32IM programs (qemu cross-check).
# gap8_add_executable() (Gap8Executable.cmake) links a program with either.
include(${CMAKE_CURRENT_SOURCE_DIR}/Gap8Executable.cmake)

add_library(rt_gap8 STATIC
  src/crt0.S
  src/camera.c
  src/cluster.c
  src/dma.c
  src/l3.c
  src/alloc.c
  src/console.c
  src/format.c
  src/stdio.c)
target_include_directories(rt_gap8 PRIVATE src)
target_link_libraries(rt_gap8 PUBLIC rt_api)
at_warnings(rt_gap8)

add_library(rt_plain STATIC
  plain/crt0.S
  plain/plain.c
  src/format.c
  src/stdio.c)
target_include_directories(rt_plain PRIVATE src)
target_link_libraries(rt_plain PUBLIC rt_api)
# Plain programs are RV32IM: no compressed instructions, no CSRs.
target_compile_options(rt_plain PRIVATE -march=rv32im -mabi=ilp32)
at_warnings(rt_plain)
