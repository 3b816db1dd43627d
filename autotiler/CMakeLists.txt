# autotiler/: the compiler. One library per layer of the flow, the CLI on top.
#   ir/      graph IR (graph.h, ops.def: the rows of the op table)
#   json/    how JSON output is written (nlohmann-json)
#   data/    tensor files (.npy)
#   front/   graph-file parser, verifier, shape inference, diagnostics
#   quant/   post-training quantisation (int8 multipliers, ranges, calibration images)
#   ref/     reference executor (fixed point, both modes; float reference)
#   tiling/  tiling search and cost model
#   ops/     the op table: one file per op, used by front, ref, tiling, memory and codegen
#   memory/  L2/L3 planning
#   codegen/ C emission
#   flow/    compile + build + run a graph (host or gap8-emu)
#   explore/ design-space exploration
#   cli/     the autotiler command
foreach(d ir json data quant ref front tiling ops memory codegen flow explore app cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
