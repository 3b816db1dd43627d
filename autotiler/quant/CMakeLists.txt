# at_quant: post-training quantisation. The parts without the graph IR: image decoding and
# preprocessing, range estimators, multipliers and tables of the int8 arithmetic, Q formats
# of fixed16, SQNR.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(JPEG REQUIRED)

add_library(at_quant_core multiplier.cc tables.cc image.cc preprocess.cc range.cc qformat.cc calibration_set.cc
            sqnr.cc)
target_include_directories(at_quant_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_quant_core PRIVATE gap8_host_io JPEG::JPEG PkgConfig::LIBPNG)
at_warnings(at_quant_core)

# at_quant: the quantiser over graphs (types and scales, parameters, the calibration run).
add_library(at_quant plan.cc params.cc quantize.cc calibration.cc agreement.cc write.cc)
target_link_libraries(at_quant PUBLIC at_quant_core at_ir at_ref PRIVATE at_ops at_data at_front)
at_warnings(at_quant)
