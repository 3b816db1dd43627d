# at_codegen_core: the C writer and the pieces node functions are emitted from (node_emit.h,
# bk_call.h); the op table's emitters use them.
add_library(at_codegen_core c_writer.cc node_emit.cc)
target_include_directories(at_codegen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_codegen_core PUBLIC at_ir at_tiling_core)
at_warnings(at_codegen_core)

# at_codegen: the C emitter, one pass per artefact (readable C99 for GAP8 and the host,
# deterministic), and the one file writer.
add_library(at_codegen app_main_emit.cc emit.cc file_writer.cc l3_layout.cc main_c.cc network_c.cc
  network_fn.cc network_h.cc plan_report.cc)
target_include_directories(at_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_codegen PUBLIC at_ir at_codegen_core at_tiling at_memory at_ops)
at_warnings(at_codegen)
