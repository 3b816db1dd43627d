# Guest programs of the kernels: the fixed emulator subset (kernels_check) and the benchmark
# (bench_conv, the table of docs/bench-kernels.md; bench_conv_quick: two layers, exit status
# = 3x3 rows below the targets, both modes). Registered as tests in tests/kernels/CMakeLists.txt.
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  gap8_add_executable(bk_kernels_check SOURCES kernels_check.c LIBS bk_gap8)
endif()
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  gap8_add_executable(bk_bench_conv SOURCES bench_conv.c LIBS bk_gap8)
endif()
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  gap8_add_executable(bk_bench_conv_quick SOURCES bench_conv.c LIBS bk_gap8)
  target_compile_definitions(bk_bench_conv_quick PRIVATE BENCH_QUICK)
endif()
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  # The same table with unpacked weights (re-laid out in every call), as generated code runs.
  gap8_add_executable(bk_bench_conv_unpacked SOURCES bench_conv.c LIBS bk_gap8)
  target_compile_definitions(bk_bench_conv_unpacked PRIVATE BENCH_UNPACKED)
endif()
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  # The int8 kernels' fixed subset (kernels8_check.c).
  gap8_add_executable(bk_kernels8_check SOURCES kernels8_check.c LIBS bk_gap8)
endif()
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  # int8 vs Fixed16 convolution benchmark (bench8_conv.c, docs/bench-kernels.md "int8").
  gap8_add_executable(bk_bench8_conv SOURCES bench8_conv.c LIBS bk_gap8)
  gap8_add_executable(bk_bench8_conv_l3 SOURCES bench8_conv.c LIBS bk_gap8)
  target_compile_definitions(bk_bench8_conv_l3 PRIVATE BENCH_LAYER=3)
endif()
if(COMMAND gap8_add_executable AND TARGET bk_gap8)
  gap8_add_executable(bk_bench8_conv_l0 SOURCES bench8_conv.c LIBS bk_gap8)
  target_compile_definitions(bk_bench8_conv_l0 PRIVATE BENCH_LAYER=0)
endif()
