#include "platform.h"

#include "address_map.h"

namespace gap8emu {
namespace {

const Platform kPlatforms[] = {
    {"gap8", kPlatGap8, 32, 6, 0x7A0, 0x7A1, false, true},
    {"pulp-open", kPlatPulpOpen, 31, 7, 0xCC0, 0xCC1, true, false},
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
