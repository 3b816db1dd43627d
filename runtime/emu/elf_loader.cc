#include "elf_loader.h"

#include <cstring>

namespace gap8emu {
namespace {

uint16_t rd16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint32_t rd32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

constexpr size_t kEhdrSize = 52;
constexpr size_t kPhdrSize = 32;
constexpr uint32_t kPtLoad = 1;
constexpr uint16_t kEmRiscv = 243;
constexpr uint32_t kMaxSegments = 64;

}  // namespace

bool parse_elf(const uint8_t* b, size_t size, ElfImage* out, std::string* err) {
  *out = ElfImage();
  if (size < kEhdrSize) return *err = "file too short for an ELF header", false;
  if (std::memcmp(b,
                  "\x7f"
                  "ELF",
                  4) != 0)
    return *err = "not an ELF file", false;
  if (b[4] != 1) return *err = "not a 32-bit ELF (EI_CLASS)", false;
  if (b[5] != 1) return *err = "not a little-endian ELF (EI_DATA)", false;
  uint16_t type = rd16(b + 16);
  if (type != 2) return *err = "not an executable ELF (e_type " + std::to_string(type) + ")", false;
  if (rd16(b + 18) != kEmRiscv) return *err = "not a RISC-V ELF (e_machine)", false;
  out->entry = rd32(b + 24);
  uint32_t phoff = rd32(b + 28);
  uint16_t phentsize = rd16(b + 42);
  uint16_t phnum = rd16(b + 44);
  if (phnum == 0) return *err = "ELF has no program headers", false;
  if (phentsize < kPhdrSize) return *err = "bad program header size", false;
  if (phnum > kMaxSegments) return *err = "too many program headers", false;
  if (phoff > size || static_cast<uint64_t>(phnum) * phentsize > size - phoff) {
    return *err = "program headers lie outside the file", false;
  }
  for (uint32_t i = 0; i < phnum; ++i) {
    const uint8_t* p = b + phoff + static_cast<size_t>(i) * phentsize;
    if (rd32(p) != kPtLoad) continue;
    uint32_t off = rd32(p + 4), paddr = rd32(p + 12), filesz = rd32(p + 16), memsz = rd32(p + 20);
    if (memsz == 0) continue;
    std::string where = "segment " + std::to_string(i);
    if (filesz > memsz) return *err = where + ": file size exceeds memory size", false;
    if (off > size || filesz > size - off)
      return *err = where + ": data lies outside the file", false;
    if (static_cast<uint64_t>(paddr) + memsz > 0x100000000ull) {
      return *err = where + ": wraps around the address space", false;
    }
    ElfSegment s;
    s.addr = paddr;
    s.memsz = memsz;
    s.data.assign(b + off, b + off + filesz);
    out->segments.push_back(std::move(s));
  }
  if (out->segments.empty()) return *err = "ELF has no loadable segment", false;
  return true;
}

}  // namespace gap8emu
