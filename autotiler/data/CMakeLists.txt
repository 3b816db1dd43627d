# at_data: tensor files (NumPy .npy), read through the project's bounded reader of user files.
add_library(at_data npy.cc)
target_include_directories(at_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_data PRIVATE gap8_host_io)
at_warnings(at_data)
