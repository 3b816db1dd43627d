# at_json: how the autotiler writes JSON (reports, --json output), on top of nlohmann-json.
find_package(nlohmann_json 3 REQUIRED)
add_library(at_json json.cc)
target_include_directories(at_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(at_json PUBLIC nlohmann_json::nlohmann_json)
at_warnings(at_json)
