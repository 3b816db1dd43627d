// Building generated C: natively with the host C compiler against rt_host + bk_host, or for
// GAP8 with the RISC-V cross compiler against rt_gap8 + bk_gap8 and the runtime's linker
// script. Compilers, flags, libraries and the linker script come from CMake (the build
// tree's autotiler_flow.txt, found at run time, and the flags file the guest build
// writes), never from this source. A PMSIS program (codegen/api.h) links runtime/pmsis too.
#pragma once

#include <string>
#include <vector>

#include "codegen/emit.h"
#include "flow/runner.h"

namespace at {

// Compiles the .c files of `files` (written in src_dir) into work_dir; *program is the
// executable (host) or the ELF (GAP8).
bool build_program(Target target, bool pmsis, const std::string& src_dir,
                   const std::vector<GeneratedFile>& files, const std::string& work_dir,
                   std::string* program, std::string* err);

// The gap8-emu binary: $AT_GAP8_EMU when set (to try another emulator build), else the one
// this build tree makes.
std::string emulator_path();

// Whether this build can produce and run programs for the target (GAP8: the guest build's
// flags file exists and the emulator is linked in); *why says what is missing.
bool target_available(Target target, std::string* why);

}  // namespace at
