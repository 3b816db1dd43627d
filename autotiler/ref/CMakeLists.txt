add_library(at_ref_ops ops.cc)
target_link_libraries(at_ref_ops PUBLIC at_ir)
at_warnings(at_ref_ops)
