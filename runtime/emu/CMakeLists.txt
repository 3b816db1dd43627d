# The GAP8 ISA emulator: library gap8emu (in-process API in emulator.h) and the gap8-emu CLI.
# The devices of the bus are listed by the address table (address_map.def), one file pair
# each.

# Host files: the PGM reader and the bounded reads of regular input files (and the output
# files), shared with the AutoTiler, which sees nothing else of the emulator.
add_library(gap8_host_io host_io/pgm.cc host_io/host_file.cc)
target_include_directories(gap8_host_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host_io)
at_warnings(gap8_host_io)

add_library(gap8emu
  address_map.cc
  bus.cc
  camera.cc
  cluster_ctrl.cc
  cluster_dma.cc
  console_exit.cc
  debug_device.cc
  elf_loader.cc
  emulator.cc
  event_unit.cc
  exec.cc
  fc_tcdm.cc
  fetch.cc
  icache.cc
  isa.cc
  l1_tcdm.cc
  l2.cc
  machine.cc
  memory.cc
  platform.cc
  report.cc
  spi.cc
  stub_regs.cc
  timer.cc
  udma.cc)
target_include_directories(gap8emu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gap8emu PUBLIC gap8_host_io)
at_warnings(gap8emu)

add_executable(gap8-emu main.cc)
target_link_libraries(gap8-emu PRIVATE gap8emu)
at_warnings(gap8-emu)

# The register header of the target runtime, written from the address table.
add_executable(gap8_gen_regs gen_regs.cc address_map.cc)
at_warnings(gap8_gen_regs)
set(GAP8_REGS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/gap8_map.h)
add_custom_command(OUTPUT ${GAP8_REGS_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND gap8_gen_regs ${GAP8_REGS_HEADER}
  DEPENDS gap8_gen_regs
  COMMENT "Generating the GAP8 register header from address_map.def")
add_custom_target(gap8_regs_header ALL DEPENDS ${GAP8_REGS_HEADER})
set(GAP8_REGS_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated PARENT_SCOPE)
