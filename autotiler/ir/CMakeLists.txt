add_library(at_ir graph.cc)
target_include_directories(at_ir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
at_warnings(at_ir)
