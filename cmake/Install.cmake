# `cmake --install BUILD --prefix PREFIX`: the two commands, the host runtime and kernels
# (libraries and headers) with an exported CMake package (find_package(GAP8AutoTiler)) and a
# pkg-config file (gap8-autotiler), and, when the guest build ran, the GAP8 runtime and
# kernels with the linker scripts and the toolchain file (docs/install.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/GAP8AutoTiler)
set(AT_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/gap8-autotiler)

install(TARGETS autotiler gap8-emu EXPORT GAP8AutoTilerTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rt_api rt_host bk_host EXPORT GAP8AutoTilerTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/runtime/include/rt ${CMAKE_SOURCE_DIR}/runtime/host/include/rt
                  ${CMAKE_SOURCE_DIR}/basic_kernels/include/bk
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT GAP8AutoTilerTargets NAMESPACE GAP8AutoTiler:: DESTINATION ${AT_CMAKE_DIR})

# What `run`, `eval` and the other commands that build programs need from an installed
# autotiler: the install tree's autotiler_flow.txt (autotiler/flow/toolchain.cc finds it below
# the prefix, {build} there being the prefix), the PMSIS subset (headers, host library) and,
# with the guest build, the GAP8 flags file of the same layout.
install(TARGETS pmsis_host ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/runtime/pmsis/include/ DESTINATION ${AT_SHARE_DIR}/pmsis/include)
set(_at_emu "")
if(TARGET gap8-emu)
  set(_at_emu "{build}/${CMAKE_INSTALL_BINDIR}/gap8-emu")
endif()
set(_at_flow_installed ${CMAKE_BINARY_DIR}/install/autotiler_flow.txt)
file(GENERATE OUTPUT ${_at_flow_installed} CONTENT
"source=.
host_cc=${CMAKE_C_COMPILER}
host_cflags=-std=c99 -O2 -I{build}/${CMAKE_INSTALL_INCLUDEDIR}
host_libs={build}/${CMAKE_INSTALL_LIBDIR}/libbk_host.a {build}/${CMAKE_INSTALL_LIBDIR}/librt_host.a -lpthread
pmsis_host_cflags=-I{build}/${AT_SHARE_DIR}/pmsis/include
pmsis_host_libs={build}/${CMAKE_INSTALL_LIBDIR}/libpmsis_host.a
gap8_config={build}/${AT_SHARE_DIR}/gap8/autotiler_flow_gap8.txt
emu=${_at_emu}
")
install(FILES ${_at_flow_installed} DESTINATION ${AT_SHARE_DIR})

if(GAP8_GUEST_ENABLED)
  install(FILES ${GAP8_GUEST_DIR}/runtime/gap8/librt_gap8.a
                ${GAP8_GUEST_DIR}/basic_kernels/src/libbk_gap8.a
                ${GAP8_GUEST_DIR}/runtime/pmsis/libpmsis_gap8.a
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/gap8)
  install(FILES ${CMAKE_SOURCE_DIR}/runtime/gap8/gap8.ld ${CMAKE_SOURCE_DIR}/runtime/gap8/toolchain.cmake
          DESTINATION ${AT_SHARE_DIR}/gap8)
  install(FILES ${GAP8_GUEST_DIR}/autotiler_flow_gap8_installed.txt
          DESTINATION ${AT_SHARE_DIR}/gap8 RENAME autotiler_flow_gap8.txt)
  install(FILES ${CMAKE_BINARY_DIR}/runtime/emu/generated/gap8_map.h DESTINATION ${AT_SHARE_DIR}/gap8/include)
  set(AT_INSTALL_GAP8 TRUE)
else()
  set(AT_INSTALL_GAP8 FALSE)
endif()

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/GAP8AutoTilerConfig.cmake.in
  ${CMAKE_BINARY_DIR}/GAP8AutoTilerConfig.cmake INSTALL_DESTINATION ${AT_CMAKE_DIR}
  PATH_VARS AT_SHARE_DIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/GAP8AutoTilerConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/GAP8AutoTilerConfig.cmake
              ${CMAKE_BINARY_DIR}/GAP8AutoTilerConfigVersion.cmake
        DESTINATION ${AT_CMAKE_DIR})

# Relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH AT_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" AT_PC_TO_PREFIX "${AT_PC_TO_PREFIX}")
configure_file(${CMAKE_SOURCE_DIR}/cmake/gap8-autotiler.pc.in
  ${CMAKE_BINARY_DIR}/gap8-autotiler.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/gap8-autotiler.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
