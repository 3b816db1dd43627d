# The kernel library: bk_host (host build, C99, runs on threads through rt_host) and
# bk_gap8 (guest build, Xpulp inner loops).
set(BK_SOURCES setbias.c conv.c conv_hwc.c conv_chw2.c conv_p1x1.c conv_c1.c pool.c eltwise.c linear.c
  global_avgpool.c)
if(GAP8_TARGET)
  set(BK_LIB bk_gap8)
else()
  set(BK_LIB bk_host)
endif()
add_library(${BK_LIB} STATIC ${BK_SOURCES})
target_include_directories(${BK_LIB} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(${BK_LIB} PUBLIC rt_api)
set_target_properties(${BK_LIB} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(GAP8_TARGET)
  target_compile_options(${BK_LIB} PRIVATE -O3)
endif()
at_warnings(${BK_LIB})
