# The GAP8 emulator (runtime/emu): random instruction words in a small program image, and
# random ELF files. gap8emu is instrumented like at_front (see front.cmake).
at_add_fuzzer(emu_insn ${CMAKE_CURRENT_LIST_DIR}/fuzz_emu_insn.cc)
target_link_libraries(fuzz_emu_insn PRIVATE gap8emu)
at_add_fuzzer(emu_elf ${CMAKE_CURRENT_LIST_DIR}/fuzz_emu_elf.cc)
target_link_libraries(fuzz_emu_elf PRIVATE gap8emu)
# Undefined behaviour stops the run (the default only reports it), so that fuzz.sh fails.
target_compile_options(gap8emu PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined)
target_compile_options(fuzz_emu_insn PRIVATE -fno-sanitize-recover=undefined)
target_compile_options(fuzz_emu_elf PRIVATE -fno-sanitize-recover=undefined)
# The interpreter is one very large function: clang with coverage and sanitizers takes about
# 5 minutes on it at -O2 (3 at -O1) and 5 s at -O0. Fuzzing at -O0 finds the same bugs.
set_source_files_properties(${CMAKE_SOURCE_DIR}/runtime/emu/exec.cc TARGET_DIRECTORY gap8emu
                            PROPERTIES COMPILE_OPTIONS -O0)
