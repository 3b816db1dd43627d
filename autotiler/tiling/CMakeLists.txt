# at_tiling_core: the tiler's value types, the cost model (constants in cost_table.inc) and
# the pieces every op's tiling is built from (build.h); they know no op.
add_library(at_tiling_core node_kernel.cc cost_model.cc build.cc tiling_types.cc)
target_include_directories(at_tiling_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_tiling_core PUBLIC at_ir rt_api)
# bk_*_buffer_size() sizes the kernel scratch exactly: the host build of the kernels has them
# (the rest of bk_host needs rt_host to link).
target_link_libraries(at_tiling_core PUBLIC bk_host rt_host)
at_warnings(at_tiling_core)

# at_tiling: the tiling search over the op table's candidates.
add_library(at_tiling tiling.cc fuse8.cc)
target_link_libraries(at_tiling PUBLIC at_tiling_core at_ops)
at_warnings(at_tiling)
