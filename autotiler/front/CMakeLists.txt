# at_front: graph-file parser, verifier (with shape inference), per-node statistics.
add_library(at_front diag.cc parse.cc verify.cc stats.cc)
target_link_libraries(at_front PUBLIC at_ir PRIVATE yaml-cpp)
at_warnings(at_front)
