# at_codegen: the C emitter (readable C99 for GAP8 and the host, deterministic).
add_library(at_codegen app_main_emit.cc c_writer.cc emit.cc network_fn.cc)
target_include_directories(at_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_codegen PUBLIC at_ir at_tiling at_memory)
at_warnings(at_codegen)
