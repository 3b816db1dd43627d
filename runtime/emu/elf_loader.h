// A bounds-checked reader of 32-bit little-endian RISC-V ELF executables: the loadable
// segments and the entry point. Any malformed input is a clean error, never a crash.
#ifndef GAP8EMU_ELF_LOADER_H
#define GAP8EMU_ELF_LOADER_H

#include <cstdint>
#include <string>
#include <vector>

namespace gap8emu {

struct ElfSegment {
  uint32_t addr = 0;   // physical (load) address
  uint32_t memsz = 0;  // bytes in memory; bytes past data.size() are zero
  std::vector<uint8_t> data;
};

struct ElfImage {
  uint32_t entry = 0;
  std::vector<ElfSegment> segments;
};

bool parse_elf(const uint8_t* bytes, size_t size, ElfImage* out, std::string* err);

}  // namespace gap8emu

#endif  // GAP8EMU_ELF_LOADER_H
