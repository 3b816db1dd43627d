// Shared checks of the emulator fuzz targets: a run must end (the small --max-cycles bounds
// it), with a known exit code, a message for every fault, valid statistics, and the same
// result when repeated (determinism).
#ifndef FUZZ_EMU_COMMON_H
#define FUZZ_EMU_COMMON_H

#include <string>

#include "emulator.h"

namespace fuzz_emu {

constexpr uint64_t kMaxCycles = 20000;  // FC cycles of simulated time per run

inline bool known_exit(const gap8emu::RunResult& r) {
  if (r.reason == gap8emu::StopReason::kExit) return r.exit_code == (r.guest_status & 0xff);
  return r.exit_code == gap8emu::exit_code_of(r.reason, 0) && !r.message.empty();
}

inline void check(const gap8emu::RunResult& a, const gap8emu::RunResult& b) {
  if (!known_exit(a)) __builtin_trap();
  if (a.exit_code != b.exit_code || a.message != b.message || a.console != b.console ||
      a.stats.fc_cycles != b.stats.fc_cycles || a.stats.instructions != b.stats.instructions)
    __builtin_trap();  // not deterministic
  if (gap8emu::stats_json(a) != gap8emu::stats_json(b)) __builtin_trap();
}

}  // namespace fuzz_emu

#endif  // FUZZ_EMU_COMMON_H
