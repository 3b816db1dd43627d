# at_front_core: located diagnostics and size checks, what the op table (ops/) reports with.
add_library(at_front_core diag.cc size_checks.cc)
target_link_libraries(at_front_core PUBLIC at_ir)
at_warnings(at_front_core)

# at_front: graph-file parser, verifier (with shape inference), per-node statistics; the
# per-op parts come from the op table.
add_library(at_front parse.cc verify.cc stats.cc write_graph.cc)
target_link_libraries(at_front PUBLIC at_ir at_front_core PRIVATE at_ops yaml-cpp)
at_warnings(at_front)

# at_front_onnx: the ONNX importer (front/onnx/).
add_subdirectory(onnx)
