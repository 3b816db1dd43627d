#include "address_map.h"

namespace gap8emu {
namespace {

using namespace map_detail;

const Row kRows[] = {
#define GAP8_ROW(name, base, size, device, view, platforms, masters) \
  {#name, base, size, kind_of(device), dev_of(device), view, platforms, masters},
#include "address_map.def"
#undef GAP8_ROW
};

}  // namespace

const Row* map_rows(size_t* count) {
  *count = sizeof kRows / sizeof kRows[0];
  return kRows;
}

}  // namespace gap8emu
