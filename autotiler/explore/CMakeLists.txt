# at_explore: design-space exploration (power model and its fit, operating points, the
# closed-loop braking analysis, the HTML/JSON report).
find_package(NLopt REQUIRED)
find_package(urdfdom REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# The default drone description is compiled in (no path to find at run time).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/crazyflie2.urdf AT_URDF_TEXT)
configure_file(crazyflie2_urdf.cc.in ${CMAKE_CURRENT_BINARY_DIR}/crazyflie2_urdf.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/crazyflie2.urdf)

add_library(at_explore
  ${CMAKE_CURRENT_BINARY_DIR}/crazyflie2_urdf.cc
  explore_input.cc
  paper_figures.cc
  power_model.cc
  frame_model.cc
  power_fit.cc
  operating_points.cc
  quadrotor.cc
  braking.cc
  closed_loop.cc
  report.cc
  report_json.cc
  report_html.cc
  svg.cc
)
target_include_directories(at_explore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(at_explore SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(at_explore PRIVATE at_json yaml-cpp NLopt::nlopt ${urdfdom_LIBRARIES}
  PkgConfig::TINYXML)
at_warnings(at_explore)

# The glue from a compile-flow run (flow/run.h) to the exploration's input.
if(TARGET at_flow)
  add_library(at_explore_flow flow_input.cc)
  target_link_libraries(at_explore_flow PUBLIC at_explore at_flow)
  at_warnings(at_explore_flow)
endif()
