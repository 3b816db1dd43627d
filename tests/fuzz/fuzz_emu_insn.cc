// libFuzzer target: random instruction words run by the GAP8 emulator. The input is a
// program image (byte 0 picks the platform and seeds the registers, the rest is code at
// the start of L2 and of L1, so that cluster cores started anywhere find code too). The
// FC's registers point into the memories and devices, so loads and stores reach them.
// No input may crash, leak or hang the host; every run ends with a known exit code.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator.h"
#include "fuzz_emu_common.h"
#include "isa.h"

namespace {

gap8emu::RunResult run_once(const uint8_t* data, size_t size) {
  gap8emu::EmuConfig cfg;
  cfg.platform = (data[0] & 1) ? "pulp-open" : "gap8";
  cfg.max_cycles = fuzz_emu::kMaxCycles;
  gap8emu::Emulator emu(cfg);
  std::vector<uint8_t> code(data + 1, data + size);
  std::string err;
  if (!emu.load_raw(0x1C000000u, code, &err) || !emu.load_raw(0x10000000u, code, &err))
    __builtin_trap();  // at most 64 KB: fits both
  emu.set_entry(0x1C000000u);
  // Bases the random loads and stores can reach: L2, L1, FC memory, cluster peripherals
  // (event unit, DMA), SoC peripherals (uDMA, console, exit), the debug device.
  static const uint32_t kBases[] = {0x1C000000u, 0x1C040000u, 0x10000000u, 0x10008000u,
                                    0x1B000000u, 0x10200000u, 0x10204000u, 0x10204400u,
                                    0x1A102000u, 0x1A10F000u, 0x1A1F0000u, 0x1A104000u};
  const size_t nb = sizeof kBases / sizeof kBases[0];
  for (int r = 1; r < 32; ++r) {
    if (r == 2) continue;  // sp: the default stack at the top of L2
    emu.set_reg(8, r, kBases[(static_cast<size_t>(r) + data[0]) % nb] + 4u * (r & 7));
  }
  return emu.run();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3 || size > 1 + 64 * 1024) return 0;
  gap8emu::RunResult a = run_once(data, size), b = run_once(data, size);
  fuzz_emu::check(a, b);
  // The disassembler on the first halfword positions of the image (the decoder's table
  // scan is slow under the sanitizers; the run above already decoded what it executed).
  for (size_t i = 1; i + 4 <= size && i < 1 + 2 * 128; i += 2) {
    uint32_t w = static_cast<uint32_t>(data[i]) | (static_cast<uint32_t>(data[i + 1]) << 8) |
                 (static_cast<uint32_t>(data[i + 2]) << 16) |
                 (static_cast<uint32_t>(data[i + 3]) << 24);
    if (gap8emu::disasm_word(w, 0x1C000000u + static_cast<uint32_t>(i - 1)).empty())
      __builtin_trap();
  }
  return 0;
}
