# at_ops: the op table (ops/op.h): one file per op, the rows in ir/ops.def. Every .cc here is
# part of it, so adding an op is adding its file and its row.
file(GLOB at_ops_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/int8/*.cc)
list(SORT at_ops_sources)
add_library(at_ops ${at_ops_sources})
target_include_directories(at_ops PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_ops PUBLIC at_ir at_front_core at_tiling_core at_codegen_core at_ref_ops
  PRIVATE Eigen3::Eigen)
at_warnings(at_ops)
