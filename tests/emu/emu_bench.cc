// Speed benchmark of the emulator (not a test): host CPU seconds and simulated instructions
// per host second on one host core, for DroNet's frame (the generated program), the 8-core
// kernel benchmark (bk_bench_conv_quick: two DroNet layers on 1 and 8 cores) and a
// single-core RV32IM program, each in the default scheduler and in --lockstep, with a check
// that both give the same cycles, statistics and console. The single-core program is also
// timed under qemu-riscv32 when it is installed. Usage: emu_bench [GUEST_DIR]; see
// docs/bench-emulator.md.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "emulator.h"

namespace {

// CPU time, not wall time: the host is shared, and the figure is "per host core".
double cpu_s() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double children_cpu_s() {
  struct rusage u;
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

struct Timed {
  double seconds = 0;
  gap8emu::RunResult r;
};

// Best of three (the host is shared).
Timed time_run(const std::string& elf, bool lockstep) {
  gap8emu::EmuConfig cfg;
  cfg.lockstep = lockstep;
  Timed t;
  t.seconds = 1e30;
  for (int k = 0; k < 3; ++k) {
    const double t0 = cpu_s();
    t.r = gap8emu::run_elf(elf, cfg);
    t.seconds = std::min(t.seconds, cpu_s() - t0);
  }
  return t;
}

bool bench(const std::string& elf, const char* label, double* default_mips) {
  const Timed a = time_run(elf, false), l = time_run(elf, true);
  if (a.r.exit_code != 0) {
    std::fprintf(stderr, "%s: exit %d %s\n", elf.c_str(), a.r.exit_code, a.r.message.c_str());
    return false;
  }
  const double n = static_cast<double>(a.r.stats.instructions);
  const bool same = gap8emu::stats_json(a.r) == gap8emu::stats_json(l.r) &&
                    a.r.console == l.r.console && a.r.message == l.r.message;
  *default_mips = n / a.seconds / 1e6;
  std::printf("%-24s %11.0f instr %11llu cl cycles\n", label, n,
              static_cast<unsigned long long>(a.r.stats.cl_cycles));
  std::printf("  %-10s %8.3f s CPU %8.1f M instr/s\n", "default", a.seconds, *default_mips);
  std::printf("  %-10s %8.3f s CPU %8.1f M instr/s\n", "--lockstep", l.seconds,
              n / l.seconds / 1e6);
  std::printf("  speed-up %.2fx, cycles, statistics and console %s\n", l.seconds / a.seconds,
              same ? "identical" : "DIFFER");
  return same;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : GAP8_GUEST_DIR_DEFAULT;
  const std::string g = dir + "/tests/guest/";
  double dronet = 0, kernels = 0, single = 0;
  bool ok = bench(g + "autotiler/generated_dronet.elf", "DroNet frame (9 cores)", &dronet);
  ok = bench(g + "kernels/bk_bench_conv_quick.elf", "8-core kernel benchmark", &kernels) && ok;
  ok = bench(g + "isa/bench_rv32.elf", "single-core RV32IM", &single) && ok;
  // qemu-riscv32 on the same static single-core binary (CPU time of the child).
  const std::string cmd = "qemu-riscv32 " + g + "isa/bench_rv32.elf > /dev/null 2>&1";
  double best = 1e30;
  for (int k = 0; k < 3; ++k) {
    const double t0 = children_cpu_s();
    if (std::system(cmd.c_str()) != 0) {
      std::printf("qemu-riscv32 not available\n");
      return ok ? 0 : 1;
    }
    best = std::min(best, children_cpu_s() - t0);
  }
  const gap8emu::RunResult r = gap8emu::run_elf(g + "isa/bench_rv32.elf", gap8emu::EmuConfig());
  const double q = static_cast<double>(r.stats.instructions) / best / 1e6;
  std::printf(
      "single-core RV32IM under qemu-riscv32: %.3f s CPU %.1f M instr/s (gap8-emu / qemu "
      "= %.2f)\n",
      best, q, single / q);
  return ok ? 0 : 1;
}
