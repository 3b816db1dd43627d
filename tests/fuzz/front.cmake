# The graph-file parser (front end). at_front is instrumented too (coverage feedback and
# sanitizers inside the parser); the fuzz configuration builds only fuzz targets, so this
# does not leak into other builds.
at_add_fuzzer(parser ${CMAKE_CURRENT_LIST_DIR}/fuzz_parser.cc)
target_link_libraries(fuzz_parser PRIVATE at_front)
target_compile_options(at_front PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

# Names and paths through generate into a compiler run (emitted C compiles, or the graph is
# a located error).
at_add_fuzzer(names ${CMAKE_CURRENT_LIST_DIR}/fuzz_names.cc)
target_link_libraries(fuzz_names PRIVATE at_flow at_front)
add_dependencies(fuzz_names rt_host bk_host)  # the host target only (gap8-emu is instrumented here)
