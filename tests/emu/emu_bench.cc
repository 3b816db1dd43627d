// Speed benchmark of the emulator (not a test): simulated instructions per host second on
// one host core, for the single-core RV32IM workload (also timed under qemu-riscv32) and the
// 8-core cluster workload. Usage: emu_bench [GUEST_DIR]; see docs/bench-emulator.md.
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

bool run(const std::string& elf, const char* label, double* mips) {
  gap8emu::EmuConfig cfg;
  double best = 1e30;
  gap8emu::RunResult r;
  for (int k = 0; k < 3; ++k) {  // best of three: the host is shared
    double t0 = cpu_s();
    r = gap8emu::run_elf(elf, cfg);
    best = std::min(best, cpu_s() - t0);
  }
  if (r.exit_code != 0) {
    std::fprintf(stderr, "%s: exit %d %s\n", elf.c_str(), r.exit_code, r.message.c_str());
    return false;
  }
  *mips = static_cast<double>(r.stats.instructions) / best / 1e6;
  std::printf("%-28s %12llu instr %8.3f s CPU %8.1f M instr/s (gap8-emu, timing on)\n", label,
              static_cast<unsigned long long>(r.stats.instructions), best, *mips);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = argc > 1 ? argv[1] : GAP8_GUEST_DIR_DEFAULT;
  std::string isa = dir + "/tests/guest/isa/";
  double single = 0, cluster = 0;
  if (!run(isa + "bench_rv32.elf", "single-core RV32IM", &single)) return 1;
  if (!run(isa + "bench_cluster.elf", "8-core cluster", &cluster)) return 1;
  // qemu-riscv32 on the same static binary (CPU time of the child: one host core).
  std::string cmd = "qemu-riscv32 " + isa + "bench_rv32.elf > /dev/null";
  double best = 1e30;
  for (int k = 0; k < 3; ++k) {
    double t0 = children_cpu_s();
    if (std::system(cmd.c_str()) != 0) {
      std::printf("qemu-riscv32 not available\n");
      return 0;
    }
    best = std::min(best, children_cpu_s() - t0);
  }
  gap8emu::RunResult r = gap8emu::run_elf(isa + "bench_rv32.elf", gap8emu::EmuConfig());
  double q = static_cast<double>(r.stats.instructions) / best / 1e6;
  std::printf("%-28s %12llu instr %8.3f s CPU %8.1f M instr/s (qemu-riscv32)\n",
              "single-core RV32IM", static_cast<unsigned long long>(r.stats.instructions), best, q);
  std::printf("gap8-emu / qemu-riscv32 = %.2f\n", single / q);
  return 0;
}
