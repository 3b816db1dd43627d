# gap8_add_executable(name SOURCES src... [LIBS lib...] [PLAIN])
#
# Builds ${name}.elf in the current binary directory for GAP8 (guest build only): links the
# sources and LIBS with rt_gap8 and runtime/gap8/gap8.ld (FC + cluster program), or with
# PLAIN, with rt_plain and plain.ld (a plain RV32IM program on Linux system calls that runs
# under both qemu-riscv32 and gap8-emu; its sources are compiled for RV32IM). A map file
# ${name}.map is written beside it.
#
# picolibc and libgcc have no rv32imc multilib: the link runs with -march=rv32im so that the
# driver picks the rv32im/ilp32 libraries (they only lack compressed encodings).
set(GAP8_RUNTIME_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "runtime/gap8 source folder")

function(gap8_add_executable name)
  cmake_parse_arguments(ARG "PLAIN" "" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "gap8_add_executable(${name}): no SOURCES")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  if(ARG_PLAIN)
    set(script ${GAP8_RUNTIME_DIR}/plain.ld)
    target_compile_options(${name} PRIVATE -march=rv32im -mabi=ilp32)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} rt_plain)
  else()
    set(script ${GAP8_RUNTIME_DIR}/gap8.ld)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} rt_gap8)
  endif()
  # -u stdout: the runtime's stdio.c defines picolibc's streams, but libc is searched after
  # the runtime library, too late to pull it in on demand.
  target_link_options(${name} PRIVATE -march=rv32im -mabi=ilp32 -T${script} -Wl,-u,stdout
                      -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${script})
  at_warnings(${name})
endfunction()
