# One build for the whole project. Configured normally it builds the host side (the
# AutoTiler, the emulator, the host runtime, the kernels for the host, the tests) and, as an
# external project with runtime/gap8/toolchain.cmake, the GAP8 side of the same tree (the
# target runtime, the kernels for GAP8 and the guest test programs).
cmake_minimum_required(VERSION 3.25)
project(gap8_autotiler LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ProjectWarnings)

if(CMAKE_CROSSCOMPILING)
  # The GAP8 guest build (see runtime/gap8/toolchain.cmake).
  set(GAP8_TARGET ON)
  add_subdirectory(runtime)
  add_subdirectory(basic_kernels)
  add_subdirectory(tests)
  return()
endif()
set(GAP8_TARGET OFF)

option(AT_SANITIZE "Build host code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(AT_GUEST "Build the GAP8 guest side with the RISC-V cross compiler" ON)

if(AT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# The ONNX importer: Debian's protobuf and libonnx (the generated onnx::ModelProto classes).
find_package(Protobuf REQUIRED)
find_package(ONNX REQUIRED)

enable_testing()
include(Gap8Guest)

add_subdirectory(runtime)
add_subdirectory(basic_kernels)
add_subdirectory(autotiler)
add_subdirectory(tests)
