# The ONNX importer (front/onnx): model bytes -> checked graph -> layers. at_front_onnx is
# instrumented like at_front (coverage feedback and sanitizers inside the importer).
at_add_fuzzer(onnx ${CMAKE_CURRENT_LIST_DIR}/fuzz_onnx.cc)
target_link_libraries(fuzz_onnx PRIVATE at_front_onnx at_ir)
target_compile_options(at_front_onnx PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
