# The graph-file parser (front end). at_front is instrumented too (coverage feedback and
# sanitizers inside the parser); the fuzz configuration builds only fuzz targets, so this
# does not leak into other builds.
at_add_fuzzer(parser ${CMAKE_CURRENT_LIST_DIR}/fuzz_parser.cc)
target_link_libraries(fuzz_parser PRIVATE at_front)
target_compile_options(at_front PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
