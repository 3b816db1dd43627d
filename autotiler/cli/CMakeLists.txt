# The `autotiler` command: main.cc is thin; the subcommands are cmd_<name>.cc, listed in
# commands.def (see the top of that file for how to add one). Everything but main.cc is the
# library at_cli, so tests can run subcommands in memory (cli::run_main).
file(GLOB at_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
list(SORT at_cli_commands)
add_library(at_cli commands.cc args.cc common.cc ${at_cli_commands})
target_link_libraries(at_cli PUBLIC at_ir PRIVATE at_front at_ref at_json at_data)
target_link_libraries(at_cli PRIVATE at_app)  # eval, stream
# The ONNX importer (import; info, ref and eval on MODEL.onnx).
target_link_libraries(at_cli PRIVATE at_front_onnx gap8_host_io)
# Post-training quantisation (quantize; ref on int8 graphs).
target_link_libraries(at_cli PRIVATE at_quant)
# The tiler's subcommands (tile, plan, generate, run, calibrate).
target_link_libraries(at_cli PRIVATE at_flow)
# The design-space exploration report (explore).
target_link_libraries(at_cli PRIVATE at_explore_flow)
at_warnings(at_cli)

add_executable(autotiler main.cc)
target_link_libraries(autotiler PRIVATE at_cli)
at_warnings(autotiler)
