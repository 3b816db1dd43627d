# at_app: DroNet as an application: dataset walking, collision metrics, the DroNet command
# rule, the acquisition timing model, inference engines (reference; generated code through
# the flow), progress and CSV output, and the emitter of the camera main loop.
file(GLOB at_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(SORT at_app_sources)
add_library(at_app ${at_app_sources})
find_package(Threads REQUIRED)
target_link_libraries(at_app PUBLIC at_ir at_ref at_flow Threads::Threads)
at_warnings(at_app)
