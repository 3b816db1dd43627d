# The kernel library: bk_host (host build, C99, runs on threads through rt_host) and
# bk_gap8 (guest build, Xpulp inner loops).
set(BK_SOURCES setbias.c conv.c conv_hwc.c conv_chw2.c conv_p1x1.c conv_c1.c pool.c eltwise.c linear.c)
if(GAP8_TARGET)
  set(BK_LIB bk_gap8)
else()
  set(BK_LIB bk_host)
endif()

# conv_chw2.c's GAP8 inner kernels are generated into the build tree from the tool that
# schedules them, so the header always matches the tool (both builds make it; only the GAP8
# one compiles it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(BK_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(BK_GEN_CHW2 ${CMAKE_CURRENT_SOURCE_DIR}/../tools/gen_chw2.py)
add_custom_command(OUTPUT ${BK_GENERATED_DIR}/conv_chw2_gap8.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${BK_GENERATED_DIR}
  COMMAND Python3::Interpreter ${BK_GEN_CHW2} ${BK_GENERATED_DIR}/conv_chw2_gap8.h
  DEPENDS ${BK_GEN_CHW2}
  COMMENT "Generating conv_chw2_gap8.h (basic_kernels/tools/gen_chw2.py)")

add_library(${BK_LIB} STATIC ${BK_SOURCES} ${BK_GENERATED_DIR}/conv_chw2_gap8.h)
target_include_directories(${BK_LIB} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_include_directories(${BK_LIB} PRIVATE ${BK_GENERATED_DIR})
target_link_libraries(${BK_LIB} PUBLIC rt_api)
set_target_properties(${BK_LIB} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(GAP8_TARGET)
  target_compile_options(${BK_LIB} PRIVATE -O3)
endif()
at_warnings(${BK_LIB})
