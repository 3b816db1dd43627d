# at_front_onnx: the ONNX importer (docs/onnx.md). The protobuf classes are Debian's libonnx
# (libonnx-dev); nothing here parses protobuf by hand.
add_library(at_front_onnx
  onnx_diag.cc tensor.cc model.cc attrs.cc layers.cc op_ctx.cc onnx_ops.cc
  ops_window.cc ops_activation.cc ops_linear.cc ops_tensor.cc fold.cc convert.cc
  import_options.cc lower.cc import.cc run_float.cc float_input.cc)
target_include_directories(at_front_onnx PUBLIC ${CMAKE_SOURCE_DIR}/autotiler)
target_link_libraries(at_front_onnx PUBLIC at_ir onnx_proto protobuf::libprotobuf
  PRIVATE at_ops at_data gap8_host_io)
at_warnings(at_front_onnx)
