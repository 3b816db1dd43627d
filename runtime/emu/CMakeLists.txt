# The GAP8 ISA emulator: library gap8emu (in-process API in emulator.h) and the gap8-emu CLI.
add_library(gap8emu
  camera.cc
  dma.cc
  elf_loader.cc
  emulator.cc
  event_unit.cc
  exec.cc
  isa.cc
  machine.cc
  platform.cc
  report.cc
  spi.cc
  udma.cc)
target_include_directories(gap8emu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
at_warnings(gap8emu)

add_executable(gap8-emu main.cc)
target_link_libraries(gap8-emu PRIVATE gap8emu)
at_warnings(gap8-emu)
