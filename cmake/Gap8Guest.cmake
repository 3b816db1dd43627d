# The GAP8 side of the tree is the same CMake project configured again with the RISC-V
# toolchain file, as an external project inside this build. Its outputs (target runtime,
# kernels, guest test ELFs) land in ${GAP8_GUEST_DIR}.
include(ExternalProject)
include(GNUInstallDirs)
set(GAP8_GUEST_DIR ${CMAKE_BINARY_DIR}/gap8)
find_program(GAP8_CC riscv64-unknown-elf-gcc)
if(AT_GUEST AND GAP8_CC)
  set(GAP8_GUEST_ENABLED ON)
  ExternalProject_Add(gap8_guest
    SOURCE_DIR ${CMAKE_SOURCE_DIR}
    BINARY_DIR ${GAP8_GUEST_DIR}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/runtime/gap8/toolchain.cmake
               -DCMAKE_BUILD_TYPE=Release
               -DGAP8_REGS_DIR=${CMAKE_BINARY_DIR}/runtime/emu/generated
               -DAT_INSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
               -DAT_INSTALL_DATADIR=${CMAKE_INSTALL_DATADIR}
               -DAT_INSTALL_INCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
else()
  set(GAP8_GUEST_ENABLED OFF)
  message(STATUS "GAP8 guest build disabled (riscv64-unknown-elf-gcc not found or AT_GUEST=OFF)")
endif()
