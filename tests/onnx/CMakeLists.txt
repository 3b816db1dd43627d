# The ONNX importer's tests (docs/onnx.md). Models are built in C++ with libonnx's protobuf
# classes (model_builder.h); the conformance test reads Debian's libonnx-testdata, the
# PULP-DroNet v2 test reads ../shared (each skips when its data is absent).
set(AT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)
set(AT_ONNX_TESTDATA /usr/share/libonnx-testdata/data/node CACHE PATH
    "ONNX's backend node tests (Debian package libonnx-testdata)")
add_library(at_onnx_test_models model_builder.cc user_models.cc)
target_include_directories(at_onnx_test_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(at_onnx_test_models PUBLIC onnx_proto protobuf::libprotobuf)
at_warnings(at_onnx_test_models)

# The conformance runner: a library for the test and for the command that writes
# docs/onnx-conformance.md (onnx_conformance).
add_library(at_onnx_conformance conformance.cc)
target_link_libraries(at_onnx_conformance PUBLIC at_front_onnx PRIVATE gap8_host_io)
at_warnings(at_onnx_conformance)
add_executable(onnx_conformance conformance_main.cc)
target_link_libraries(onnx_conformance PRIVATE at_onnx_conformance)
target_compile_definitions(onnx_conformance PRIVATE AT_ONNX_TESTDATA="${AT_ONNX_TESTDATA}")
at_warnings(onnx_conformance)

add_executable(test_onnx model_test.cc convert_test.cc tensor_test.cc import_options_test.cc
  conformance_test.cc dronet_v2_test.cc user_models_test.cc run_float_test.cc cli_onnx_test.cc
  random_model_test.cc)
target_link_libraries(test_onnx PRIVATE at_cli at_front at_front_onnx at_onnx_conformance
  at_onnx_test_models GTest::gtest_main)
target_compile_definitions(test_onnx PRIVATE
  AT_SHARED_DIR="${AT_SHARED_DIR}"
  AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AT_ONNX_TESTDATA="${AT_ONNX_TESTDATA}")
at_warnings(test_onnx)
gtest_discover_tests(test_onnx)
