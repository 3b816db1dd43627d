add_library(at_ref_ops ops.cc int8_ops.cc int8_ctx.cc)
target_link_libraries(at_ref_ops PUBLIC at_ir at_quant_core)
at_warnings(at_ref_ops)

# at_ref: the graph-level reference (executor, weights, inputs, float reference, the int8
# integer reference executor, the outputs as .npy files).
add_library(at_ref executor.cc weights.cc input.cc float_ref.cc int8_executor.cc
  save_outputs.cc)
target_link_libraries(at_ref PUBLIC at_ir at_ref_ops PRIVATE Eigen3::Eigen gap8_host_io at_ops at_data)
at_warnings(at_ref)
