# Guest side of the autotiler (GAP8 build).
#
# 1. The flags file the autotiler's flow (autotiler/flow/toolchain.cc) reads to cross-compile
#    generated code with the flags this build compiles its own programs with (and below).
# 2. The checked-in generated DroNet (generated/dronet/) built as a GAP8 program, so the
#    golden files are known to compile for the target.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
# Generated code's functions each start on a 256-byte boundary (a way of the FC's
# instruction cache, 16 sets of 16 B): a few bytes' difference in one function (two APIs, a
# changed node) then moves the code after it in steps of 256 bytes (whole FC ways, quarter
# ways of the cluster's cache), not by any amount (docs/board.md). 1 KB, the cluster's way, costs
# DroNet 13 KB of L2, which its camera application does not have.
set(_gen_cflags "-falign-functions=256")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/autotiler_flow_gap8.txt CONTENT
"cc=${CMAKE_C_COMPILER}
cflags=${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_bt}} ${_gen_cflags} -std=c99 -I${CMAKE_SOURCE_DIR}/runtime/include -I${CMAKE_SOURCE_DIR}/basic_kernels/include
ldflags=${CMAKE_EXE_LINKER_FLAGS} -march=rv32im -mabi=ilp32 -T${GAP8_RUNTIME_DIR}/gap8.ld
libs=$<TARGET_FILE:bk_gap8> $<TARGET_FILE:rt_gap8>
pmsis_cflags=-I${CMAKE_SOURCE_DIR}/runtime/pmsis/include -I${GAP8_REGS_DIR}
pmsis_libs=-Wl,-u,stdout -Wl,--defsym=vfprintf=__i_vfprintf $<TARGET_FILE:pmsis_gap8>
")
# The same for an installed autotiler (cmake/Install.cmake installs it with the libraries,
# headers and linker script it names), its paths below the prefix, {build}.
if(NOT DEFINED AT_INSTALL_LIBDIR)  # a guest tree configured alone: GNUInstallDirs' defaults
  set(AT_INSTALL_LIBDIR lib)
  set(AT_INSTALL_DATADIR share)
  set(AT_INSTALL_INCLUDEDIR include)
endif()
set(_share "{build}/${AT_INSTALL_DATADIR}/gap8-autotiler")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/autotiler_flow_gap8_installed.txt CONTENT
"cc=${CMAKE_C_COMPILER}
cflags=${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_bt}} ${_gen_cflags} -std=c99 -I{build}/${AT_INSTALL_INCLUDEDIR}
ldflags=${CMAKE_EXE_LINKER_FLAGS} -march=rv32im -mabi=ilp32 -T${_share}/gap8/gap8.ld
libs={build}/${AT_INSTALL_LIBDIR}/gap8/libbk_gap8.a {build}/${AT_INSTALL_LIBDIR}/gap8/librt_gap8.a
pmsis_cflags=-I${_share}/pmsis/include -I${_share}/gap8/include
pmsis_libs=-Wl,-u,stdout -Wl,--defsym=vfprintf=__i_vfprintf {build}/${AT_INSTALL_LIBDIR}/gap8/libpmsis_gap8.a
")
# printf (PMSIS programs) takes picolibc's stdout from rt_gap8, which libc is searched too
# late to pull in: -u stdout, as gap8_add_executable links; and picolibc's integer-only
# vfprintf (generated code prints no floating point), 5 KB less of L2. The flow links these; make sure they are built with the guest tree.
add_custom_target(autotiler_flow_libs ALL DEPENDS bk_gap8 rt_gap8 pmsis_gap8)

set(_gen ${CMAKE_SOURCE_DIR}/generated/dronet)
if(EXISTS ${_gen}/dronet.c)
  gap8_add_executable(generated_dronet SOURCES ${_gen}/dronet.c ${_gen}/main.c LIBS bk_gap8)
  target_include_directories(generated_dronet PRIVATE ${_gen})
endif()
