// libFuzzer target: random ELF files loaded and run by the GAP8 emulator. A file the loader
// rejects must say why; one it accepts runs for a bounded simulated time and must end with
// a known exit code, deterministically. Nothing may crash, leak or hang the host.
#include <cstddef>
#include <cstdint>
#include <string>

#include "emulator.h"
#include "fuzz_emu_common.h"

namespace {

bool run_once(const uint8_t* data, size_t size, gap8emu::RunResult* r) {
  gap8emu::EmuConfig cfg;
  cfg.max_cycles = fuzz_emu::kMaxCycles;
  gap8emu::Emulator emu(cfg);
  std::string err;
  if (!emu.load_elf(data, size, &err)) {
    if (err.empty()) __builtin_trap();  // a rejection always says why
    return false;
  }
  *r = emu.run();
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  gap8emu::RunResult a, b;
  if (!run_once(data, size, &a)) return 0;
  if (!run_once(data, size, &b)) __builtin_trap();
  fuzz_emu::check(a, b);
  return 0;
}
