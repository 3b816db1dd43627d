# L2/L3 memory planning: lifetimes, planners (two-stack, one-stack, offset), passes that
# lower the peak (execution order, weight streaming), reports (table, JSON, SVG), the L3
# image.
add_library(at_memory
  planner.cc
  stack_sim.cc
  two_stack.cc
  offset_planner.cc
  memory_plan.cc
  exec_order.cc
  inplace.cc
  weight_streaming.cc
  describe.cc
  plan_svg.cc
  l3_image.cc)
target_link_libraries(at_memory PUBLIC at_ir PRIVATE at_json at_ops)
at_warnings(at_memory)
