// Helpers of the emulator tests: locating guest ELFs, a tiny RV32 encoder for hand-written
// programs, running raw code on the FC.
#ifndef GAP8EMU_TEST_UTIL_H
#define GAP8EMU_TEST_UTIL_H

#include <cstdint>
#include <string>
#include <vector>

#include "emulator.h"

namespace emutest {

// ${GAP8_GUEST_DIR}/tests/guest/isa/<name>.elf, or "" when absent.
std::string guest_elf(const std::string& name);

// 32-bit encodings.
uint32_t r_type(uint32_t f7, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op);
uint32_t i_type(int32_t imm, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op);
uint32_t s_type(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t op);
uint32_t addi(uint32_t rd, uint32_t rs1, int32_t imm);
uint32_t lui(uint32_t rd, uint32_t imm20);
uint32_t lw(uint32_t rd, uint32_t rs1, int32_t imm);
uint32_t sw(uint32_t rs2, uint32_t rs1, int32_t imm);
uint32_t jal(uint32_t rd, int32_t off);
constexpr uint32_t kEcall = 0x00000073;
// li rd, v as lui+addi.
std::vector<uint32_t> li(uint32_t rd, uint32_t v);
// exit(a0 = status) through ecall 93.
std::vector<uint32_t> exit_with(uint32_t status);

// Runs words placed at 0x1C000000 on the FC.
gap8emu::RunResult run_words(const std::vector<uint32_t>& words,
                             gap8emu::EmuConfig cfg = gap8emu::EmuConfig());

}  // namespace emutest

#endif
