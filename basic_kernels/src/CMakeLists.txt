# The kernel library: bk_host (host build, C99, runs on threads through rt_host) and
# bk_gap8 (guest build, Xpulp inner loops).
set(BK_SOURCES setbias.c conv.c conv_hwc.c conv_chw2.c conv_p1x1.c conv_c1.c pool.c eltwise.c linear.c
  global_avgpool.c conv8.c conv8_hwc.c conv8_row.c pool8.c eltwise8.c linear8.c softmax8.c
  conv8_c1v.c)
if(GAP8_TARGET)
  set(BK_LIB bk_gap8)
else()
  set(BK_LIB bk_host)
endif()

# The GAP8 inner kernels of conv_c1.c and conv_chw2.c are generated into the build tree by
# the tools that schedule them, so the headers always match the tools (both builds make
# them; only the GAP8 one compiles them).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(BK_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(BK_GENERATED_HEADERS)
foreach(gen c1 chw2 c1v8)
  set(tool ${CMAKE_CURRENT_SOURCE_DIR}/../tools/gen_${gen}.py)
  set(header ${BK_GENERATED_DIR}/conv_${gen}_gap8.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${BK_GENERATED_DIR}
    COMMAND Python3::Interpreter ${tool} ${header}
    DEPENDS ${tool}
    COMMENT "Generating conv_${gen}_gap8.h (basic_kernels/tools/gen_${gen}.py)")
  list(APPEND BK_GENERATED_HEADERS ${header})
endforeach()
# For the GAP SDK projects generate writes (autotiler/codegen: it carries these headers).
set_property(GLOBAL PROPERTY BK_GENERATED_HEADERS ${BK_GENERATED_HEADERS})

add_library(${BK_LIB} STATIC ${BK_SOURCES} ${BK_GENERATED_HEADERS})
target_include_directories(${BK_LIB} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
                                            $<INSTALL_INTERFACE:include>)
target_include_directories(${BK_LIB} PRIVATE ${BK_GENERATED_DIR})
target_link_libraries(${BK_LIB} PUBLIC rt_api)
set_target_properties(${BK_LIB} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(GAP8_TARGET)
  target_compile_options(${BK_LIB} PRIVATE -O3)
endif()
at_warnings(${BK_LIB})
