# Post-training quantisation: the parts of at_quant without the graph IR.
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
add_executable(test_quant multiplier_test.cc tables_test.cc image_test.cc preprocess_test.cc
               range_test.cc qformat_sqnr_test.cc calibration_set_test.cc
               params_test.cc int8_ops_test.cc)
target_link_libraries(test_quant PRIVATE at_quant at_ref_ops at_quant_core JPEG::JPEG PkgConfig::LIBPNG
                      GTest::gtest_main)
target_compile_definitions(test_quant PRIVATE AT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
at_warnings(test_quant)
gtest_discover_tests(test_quant)

# PULP-DroNet v2 quantised: the accuracy test and the benchmark that prints the table.
add_library(at_test_dronet_v2 STATIC dronet_v2.cc)
target_link_libraries(at_test_dronet_v2 PUBLIC at_quant at_front_onnx)
at_warnings(at_test_dronet_v2)
add_executable(bench_quant_dronet_v2 bench_quant_dronet_v2.cc)
target_link_libraries(bench_quant_dronet_v2 PRIVATE at_test_dronet_v2)
target_compile_definitions(bench_quant_dronet_v2 PRIVATE AT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
at_warnings(bench_quant_dronet_v2)
add_executable(test_quant_dronet_v2 dronet_v2_test.cc)
target_link_libraries(test_quant_dronet_v2 PRIVATE at_test_dronet_v2 GTest::gtest_main)
target_compile_definitions(test_quant_dronet_v2 PRIVATE AT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
at_warnings(test_quant_dronet_v2)
gtest_discover_tests(test_quant_dronet_v2)

# The float-to-int8 set-up the int8 tests share (quantize_random.h).
add_library(at_test_quantize STATIC quantize_random.cc)
target_include_directories(at_test_quantize PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(at_test_quantize PUBLIC at_quant at_front at_ops)
at_warnings(at_test_quantize)

# Random float graphs quantised to int8: every node against float (tests/ir's generator).
add_executable(test_quant_property int8_property_test.cc
               ${CMAKE_SOURCE_DIR}/tests/ir/random_ir_graph.cc)
target_include_directories(test_quant_property PRIVATE ${CMAKE_SOURCE_DIR}/tests/ir)
target_link_libraries(test_quant_property PRIVATE at_test_quantize GTest::gtest_main)
at_warnings(test_quant_property)
gtest_discover_tests(test_quant_property)

# The three user networks (tests/onnx/user_models) quantised in both schemes, through ref.
add_executable(test_quant_user_models user_models_quant_test.cc)
target_link_libraries(test_quant_user_models PRIVATE at_quant at_cli at_front_onnx at_data
                      at_onnx_test_models GTest::gtest_main)
at_warnings(test_quant_user_models)
gtest_discover_tests(test_quant_user_models)

add_executable(test_quant_cli cli_quantize_test.cc)
target_link_libraries(test_quant_cli PRIVATE at_cli at_test_cli at_data at_onnx_test_models GTest::gtest_main)
at_warnings(test_quant_cli)
gtest_discover_tests(test_quant_cli)

# PULP-DroNet v2 in int8 through the code generator, bit-exact on the host and gap8-emu.
# slow: the sanitizer configuration leaves it out (2.5 minutes there, 34 frames through
# generated code); the int8 code generator runs there in Int8CodegenProperty.
add_executable(test_int8_dronet_v2_run int8_dronet_v2_run_test.cc)
target_link_libraries(test_int8_dronet_v2_run PRIVATE at_test_dronet_v2 at_flow at_app GTest::gtest_main)
target_compile_definitions(test_int8_dronet_v2_run PRIVATE AT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  AT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(test_int8_dronet_v2_run PRIVATE ${CMAKE_SOURCE_DIR}/tests/autotiler)
at_test_runs_the_flow(test_int8_dronet_v2_run)
at_warnings(test_int8_dronet_v2_run)
gtest_discover_tests(test_int8_dronet_v2_run DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)

# Random int8 graphs through the code generator, bit-exact on the host and gap8-emu.
add_executable(test_int8_codegen_property int8_codegen_property_test.cc
               ${CMAKE_SOURCE_DIR}/tests/ir/random_ir_graph.cc)
target_include_directories(test_int8_codegen_property PRIVATE ${CMAKE_SOURCE_DIR}/tests/ir)
target_link_libraries(test_int8_codegen_property PRIVATE at_test_quantize at_flow
                      GTest::gtest_main)
at_test_runs_the_flow(test_int8_codegen_property)
at_warnings(test_int8_codegen_property)
gtest_discover_tests(test_int8_codegen_property)

# int8 pools with padding, ceil_mode and count_include_pad through the code generator.
add_executable(test_int8_pool_codegen int8_pool_codegen_test.cc)
target_link_libraries(test_int8_pool_codegen PRIVATE at_test_quantize at_flow
                      GTest::gtest_main)
at_test_runs_the_flow(test_int8_pool_codegen)
at_warnings(test_int8_pool_codegen)
gtest_discover_tests(test_int8_pool_codegen)

# An int8 linear layer larger than L2, its weights streamed from L3 in chunks.
add_executable(test_int8_linear_stream int8_linear_stream_test.cc)
target_link_libraries(test_int8_linear_stream PRIVATE at_test_quantize at_flow
                      GTest::gtest_main)
at_test_runs_the_flow(test_int8_linear_stream)
at_warnings(test_int8_linear_stream)
gtest_discover_tests(test_int8_linear_stream)

# int8 convs tiled over input channels and grouped convs, bit-exact on the host and gap8-emu.
add_executable(test_int8_conv_tiling int8_conv_tiling_test.cc)
target_link_libraries(test_int8_conv_tiling PRIVATE at_test_quantize at_flow
                      GTest::gtest_main)
at_test_runs_the_flow(test_int8_conv_tiling)
at_warnings(test_int8_conv_tiling)
gtest_discover_tests(test_int8_conv_tiling)

# int8 concat through the code generator: placed, copied and requantised inputs.
add_executable(test_int8_concat int8_concat_test.cc)
target_link_libraries(test_int8_concat PRIVATE at_test_quantize at_flow GTest::gtest_main)
at_test_runs_the_flow(test_int8_concat)
at_warnings(test_int8_concat)
gtest_discover_tests(test_int8_concat)
