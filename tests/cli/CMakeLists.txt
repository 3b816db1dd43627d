# The commands as a user runs them: processes (signals, --version), every command example of
# the docs, and the installed package used by another CMake project.
add_executable(test_cli_process process_test.cc)
target_link_libraries(test_cli_process PRIVATE GTest::gtest_main)
target_compile_definitions(test_cli_process PRIVATE
  AT_CLI_BIN="$<TARGET_FILE:autotiler>"
  AT_EMU_BIN="$<TARGET_FILE:gap8-emu>"
  AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AT_VERSION_EXPECTED="${PROJECT_VERSION}")
add_dependencies(test_cli_process autotiler gap8-emu)
at_test_runs_the_flow(test_cli_process)
at_warnings(test_cli_process)
gtest_discover_tests(test_cli_process)

# cmake --install into a temporary prefix; a consumer project built against it (not in the
# sanitizer configuration, whose libraries need the sanitizer runtime to link).
if(NOT AT_SANITIZE)
  add_test(NAME cli.install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
            ${CMAKE_C_COMPILER} ${PROJECT_VERSION})
endif()

# Every command example of docs/*.md and README.md exits 0 (minutes: the DroNet runs on the
# emulator and the HiMax evaluations; skipped parts say why).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.doc_examples
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.py ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR})
# COST: the longest tests start first, so they do not form the tail of a parallel run.
set_tests_properties(cli.doc_examples PROPERTIES LABELS slow COST 1000)
