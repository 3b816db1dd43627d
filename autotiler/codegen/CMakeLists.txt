# at_codegen_core: the C writer, the API table (api.h) and the pieces node functions are
# emitted from (node_emit.h, bk_call.h); the op table's emitters use them.
add_library(at_codegen_core api.cc c_writer.cc node_emit.cc)
target_include_directories(at_codegen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_codegen_core PUBLIC at_ir at_tiling_core)
at_warnings(at_codegen_core)

# The sources a GAP SDK project of generated code carries (deploy.cc): the basic kernels,
# their generated GAP8 inner loops and the kernels' rt.h on PMSIS, embedded at build time.
set(_bk ${CMAKE_SOURCE_DIR}/basic_kernels)
set(_gen ${CMAKE_BINARY_DIR}/basic_kernels/src/generated)
set(_embed "bk/include/rt/rt.h=<root>/runtime/pmsis/sdk/rt/rt.h")
set(_embed_deps ${CMAKE_SOURCE_DIR}/runtime/pmsis/sdk/rt/rt.h)
file(GLOB _bk_inc RELATIVE ${_bk}/include/bk ${_bk}/include/bk/*.h)
list(SORT _bk_inc)
foreach(f ${_bk_inc})
  string(APPEND _embed "|bk/include/bk/${f}=<root>/basic_kernels/include/bk/${f}")
  list(APPEND _embed_deps ${_bk}/include/bk/${f})
endforeach()
file(GLOB _bk_src RELATIVE ${_bk}/src ${_bk}/src/*.c ${_bk}/src/*.h)
list(SORT _bk_src)
foreach(f ${_bk_src})
  string(APPEND _embed "|bk/src/${f}=<root>/basic_kernels/src/${f}")
  list(APPEND _embed_deps ${_bk}/src/${f})
endforeach()
get_property(_bk_generated GLOBAL PROPERTY BK_GENERATED_HEADERS)
foreach(h ${_bk_generated})
  get_filename_component(f ${h} NAME)
  string(APPEND _embed "|bk/src/${f}=<gen>/${f}")
  list(APPEND _embed_deps ${_gen}/${f})
endforeach()
set(_inc ${CMAKE_CURRENT_BINARY_DIR}/deploy_sources.inc)
add_custom_command(OUTPUT ${_inc}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_inc} -DROOT=${CMAKE_SOURCE_DIR} -DGEN=${_gen}
          "-DFILES=${_embed}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sources.cmake
  DEPENDS ${_embed_deps} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sources.cmake bk_host
  COMMENT "Embedding the kernels' sources for GAP SDK projects (deploy_sources.inc)"
  VERBATIM)

# at_codegen: the C emitter, one pass per artefact (readable C99 for GAP8 and the host,
# deterministic), the deployment files, and the one file writer.
add_library(at_codegen app_main_emit.cc deploy.cc emit.cc file_writer.cc l3_layout.cc main_c.cc
  network_c.cc network_fn.cc network_h.cc plan_report.cc ${_inc})
target_include_directories(at_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(at_codegen PUBLIC at_ir at_codegen_core at_tiling at_memory at_ops PRIVATE
  at_json)
at_warnings(at_codegen)
