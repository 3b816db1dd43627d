#include "platform.h"

namespace gap8emu {
namespace {

const Platform kPlatforms[] = {
    {"gap8", 0x1A110000, 0x2000, 32, true, 6, 0x7A0, 0x7A1, false, true},
    {"pulp-open", 0x1A10F000, 0x1000, 31, false, 7, 0xCC0, 0xCC1, true, false},
};

}  // namespace

const Platform* find_platform(const std::string& name) {
  for (const Platform& p : kPlatforms) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string platform_names() {
  std::string s;
  for (const Platform& p : kPlatforms) {
    if (!s.empty()) s += '|';
    s += p.name;
  }
  return s;
}

}  // namespace gap8emu
