# runtime/host: rt/rt.h natively (C99 + pthreads) for functional runs, sanitizers and
# debugging: threads for the cluster cores, DMA as checked copies, L3 from RT_L3_IMAGE.
find_package(Threads REQUIRED)
add_library(rt_host STATIC
  src/camera.c
  src/cluster.c
  src/memory.c
  src/console.c
  ${CMAKE_CURRENT_SOURCE_DIR}/../gap8/src/format.c)
target_include_directories(rt_host PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                   $<INSTALL_INTERFACE:include>
                            PRIVATE src ${CMAKE_CURRENT_SOURCE_DIR}/../gap8/src)
target_link_libraries(rt_host PUBLIC rt_api Threads::Threads)
at_warnings(rt_host)
