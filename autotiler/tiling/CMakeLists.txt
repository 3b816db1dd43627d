# at_tiling: the tiling search and its cost model (constants in cost_table.inc).
add_library(at_tiling node_kernel.cc cost_model.cc tiling.cc)
target_include_directories(at_tiling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_tiling PUBLIC at_ir rt_api)
# bk_*_buffer_size() sizes the kernel scratch exactly: the host build of the kernels has them
# (the rest of bk_host needs rt_host to link).
target_link_libraries(at_tiling PUBLIC bk_host rt_host)
at_warnings(at_tiling)
