#include "emu_test_util.h"

#include <cstdlib>
#include <fstream>

namespace emutest {

std::string guest_elf(const std::string& name) {
  const char* dir = std::getenv("GAP8_GUEST_DIR");
  if (!dir || !*dir) return "";
  std::string p = std::string(dir) + "/tests/guest/isa/" + name + ".elf";
  std::ifstream f(p);
  return f.good() ? p : "";
}

uint32_t r_type(uint32_t f7, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return (f7 << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
uint32_t i_type(int32_t imm, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return (static_cast<uint32_t>(imm & 0xfff) << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
uint32_t s_type(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t op) {
  uint32_t u = static_cast<uint32_t>(imm);
  return (((u >> 5) & 0x7f) << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | ((u & 31) << 7) | op;
}
uint32_t addi(uint32_t rd, uint32_t rs1, int32_t imm) {
  return i_type(imm, rs1, 0, rd, 0x13);
}
uint32_t lui(uint32_t rd, uint32_t imm20) {
  return (imm20 << 12) | (rd << 7) | 0x37;
}
uint32_t lw(uint32_t rd, uint32_t rs1, int32_t imm) {
  return i_type(imm, rs1, 2, rd, 0x03);
}
uint32_t sw(uint32_t rs2, uint32_t rs1, int32_t imm) {
  return s_type(imm, rs2, rs1, 2, 0x23);
}
uint32_t jal(uint32_t rd, int32_t off) {
  uint32_t u = static_cast<uint32_t>(off);
  return (((u >> 20) & 1) << 31) | (((u >> 1) & 0x3ff) << 21) | (((u >> 11) & 1) << 20) |
         (((u >> 12) & 0xff) << 12) | (rd << 7) | 0x6f;
}
std::vector<uint32_t> li(uint32_t rd, uint32_t v) {
  uint32_t lo = v & 0xfff;
  uint32_t hi = (v >> 12) + (lo >= 0x800 ? 1 : 0);
  int32_t slo = lo >= 0x800 ? static_cast<int32_t>(lo) - 4096 : static_cast<int32_t>(lo);
  return {lui(rd, hi & 0xfffff), addi(rd, rd, slo)};
}
std::vector<uint32_t> exit_with(uint32_t status) {
  std::vector<uint32_t> w = li(10, status);
  w.push_back(addi(17, 0, 93));
  w.push_back(kEcall);
  return w;
}

gap8emu::RunResult run_words(const std::vector<uint32_t>& words, gap8emu::EmuConfig cfg) {
  gap8emu::Emulator emu(cfg);
  std::vector<uint8_t> bytes(words.size() * 4);
  for (size_t i = 0; i < words.size(); ++i) {
    for (int k = 0; k < 4; ++k) bytes[4 * i + k] = static_cast<uint8_t>(words[i] >> (8 * k));
  }
  std::string err;
  emu.load_raw(0x1C000000, bytes, &err);
  emu.set_entry(0x1C000000);
  return emu.run();
}

}  // namespace emutest
