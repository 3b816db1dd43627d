# basic_kernels/: C99 kernels working on data in L1, built for the host and for GAP8.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/CMakeLists.txt)
  add_subdirectory(src)
endif()
