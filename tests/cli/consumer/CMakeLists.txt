# A project of its own using the installed AutoTiler (tests/cli/install_test.sh): the
# generated C of a graph (made at build time by the installed autotiler command) and a
# program of its own, both linked against the installed host runtime and kernels.
cmake_minimum_required(VERSION 3.25)
project(at_consumer C)
find_package(GAP8AutoTiler 0.1 REQUIRED)

set(graph ${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_command(OUTPUT ${gen}/tiny.c ${gen}/main.c
  COMMAND GAP8AutoTiler::autotiler generate ${graph} -o ${gen}
  DEPENDS ${graph}
  COMMENT "autotiler generate tiny.yaml")
add_executable(tiny ${gen}/tiny.c ${gen}/main.c)
target_include_directories(tiny PRIVATE ${gen})
target_link_libraries(tiny PRIVATE GAP8AutoTiler::bk_host GAP8AutoTiler::rt_host)

add_executable(relu relu.c)
target_link_libraries(relu PRIVATE GAP8AutoTiler::bk_host GAP8AutoTiler::rt_host)
