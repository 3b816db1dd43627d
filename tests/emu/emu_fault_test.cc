// Guest faults stop the run with the core, PC, instruction and reason, and a distinct exit
// code; bad ELF files are clean errors; platform table differences.
#include <gtest/gtest.h>

#include <set>

#include "emu_test_util.h"

using namespace gap8emu;
using namespace emutest;

namespace {

std::vector<uint32_t> cat(std::vector<uint32_t> a, const std::vector<uint32_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(EmuFault, ExitCodesAreDistinct) {
  std::set<int> codes;
  for (StopReason r : {StopReason::kLoadError, StopReason::kUsageError, StopReason::kBadAddress,
                       StopReason::kMisaligned, StopReason::kIllegalInstruction,
                       StopReason::kStackOverflow, StopReason::kMaxCycles, StopReason::kDeadlock,
                       StopReason::kBadSyscall, StopReason::kDeviceError}) {
    EXPECT_TRUE(codes.insert(exit_code_of(r, 0)).second) << stop_reason_name(r);
  }
}

TEST(EmuFault, ExitStatusThroughEcall) {
  RunResult r = run_words(exit_with(42));
  EXPECT_EQ(r.reason, StopReason::kExit);
  EXPECT_EQ(r.exit_code, 42);
  EXPECT_TRUE(r.message.empty());
}

TEST(EmuFault, ExitRegister) {
  auto w = cat(li(5, 0x1A1040A0), li(6, 0x80000007));
  w.push_back(sw(6, 5, 0));
  RunResult r = run_words(w);
  EXPECT_EQ(r.reason, StopReason::kExit);
  EXPECT_EQ(r.exit_code, 7);
}

TEST(EmuFault, IllegalInstruction) {
  RunResult r = run_words({addi(10, 0, 1), 0xffffffff});
  EXPECT_EQ(r.reason, StopReason::kIllegalInstruction);
  EXPECT_EQ(r.exit_code, 102);
  EXPECT_EQ(r.message, "fc pc=0x1c000004 `illegal 0xffffffff`: illegal instruction 0xffffffff");
}

TEST(EmuFault, AccessOutsideMemory) {
  auto w = cat(li(5, 0x30000000), {lw(6, 5, 8)});
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 100);
  EXPECT_EQ(r.message,
            "fc pc=0x1c000008 `lw t1, 8(t0)`: load of 4 bytes at 0x30000008 outside any memory "
            "or device");
}

TEST(EmuFault, MisalignedDeviceAccess) {
  auto w = cat(li(5, 0x1A102181), {lw(6, 5, 0)});
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 101) << r.message;
  EXPECT_NE(r.message.find("misaligned device load"), std::string::npos) << r.message;
}

TEST(EmuFault, StackOverflowBelowTheDeclaredLimit) {
  // The debug device's +0xC declares the writing core's stack limit; sp starts at the end
  // of L2 (0x1C080000).
  auto w = cat(li(5, 0x1A1F0000), li(6, 0x1C07F000));
  w.push_back(sw(6, 5, 12));
  w.push_back(addi(2, 2, -2048));
  w.push_back(addi(2, 2, -2048));  // sp == limit: fine
  w.push_back(addi(2, 2, -16));    // below
  w = cat(w, exit_with(0));
  RunResult r = run_words(w);
  EXPECT_EQ(r.reason, StopReason::kStackOverflow);
  EXPECT_EQ(r.exit_code, 103);
  EXPECT_NE(r.message.find("addi sp, sp, -16"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("sp=0x1c07eff0 below the stack limit 0x1c07f000"), std::string::npos)
      << r.message;
}

TEST(EmuFault, MaxCycles) {
  EmuConfig cfg;
  cfg.max_cycles = 1000;
  RunResult r = run_words({jal(0, 0)}, cfg);
  EXPECT_EQ(r.reason, StopReason::kMaxCycles);
  EXPECT_EQ(r.exit_code, 104);
  EXPECT_NE(r.message.find("fc pc=0x1c000000 `jal zero, 0x1c000000`"), std::string::npos)
      << r.message;
  EXPECT_GE(r.stats.fc_cycles, 1000u);
  EXPECT_LE(r.stats.fc_cycles, 1002u);
}

TEST(EmuFault, UnknownSystemCallAndEbreak) {
  RunResult r = run_words({addi(17, 0, 1), kEcall});
  EXPECT_EQ(r.exit_code, 106);
  EXPECT_NE(r.message.find("ecall with a7=1"), std::string::npos);
  r = run_words({0x00100073});
  EXPECT_EQ(r.exit_code, 106);
}

TEST(EmuFault, DeviceMisuse) {
  // The FC may not program the cluster DMA.
  auto w = cat(li(5, 0x10201800), {sw(0, 5, 0)});
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 107) << r.message;
}

TEST(EmuFault, FetchOutsideMemory) {
  auto w = cat(li(5, 0x1A100000), {i_type(0, 5, 0, 0, 0x67)});  // jalr x0, 0(t0)
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 100);
  EXPECT_NE(r.message.find("instruction fetch"), std::string::npos) << r.message;
}

TEST(EmuFault, ConsoleAndWriteSyscall) {
  // FC console on gap8: 0x1A110000 + (32 << 7).
  auto w = cat(li(5, 0x1A111000), li(6, 'h'));
  w.push_back(sw(6, 5, 0));
  w.push_back(addi(6, 0, '\n'));
  w.push_back(sw(6, 5, 0));
  w = cat(w, exit_with(0));
  RunResult r = run_words(w);
  EXPECT_EQ(r.exit_code, 0) << r.message;
  EXPECT_EQ(r.console, "h\n");
}

TEST(EmuFault, PlatformTable) {
  // csrr a0, mhartid; srli a0, a0, 5; exit(a0): FC cluster id 32 on gap8, 31 on pulp-open.
  std::vector<uint32_t> w = {i_type(0xF14, 0, 2, 10, 0x73), i_type(5, 10, 5, 10, 0x13),
                             addi(17, 0, 93), kEcall};
  EXPECT_EQ(run_words(w).exit_code, 32);
  EmuConfig cfg;
  cfg.platform = "pulp-open";
  EXPECT_EQ(run_words(w, cfg).exit_code, 31);
  // The standard counters: GAP8's cores have none and read 0 (writes to the machine views
  // are ignored); pulp-open counts mcycle and reads 0 for minstret (GAP8.md).
  auto csr_exit = [](uint32_t csr) {
    return std::vector<uint32_t>{i_type(static_cast<int32_t>(csr), 0, 2, 10, 0x73), addi(17, 0, 93),
                                 kEcall};
  };
  for (uint32_t csr : {0xB00u, 0xB02u, 0xB80u, 0xC00u, 0xC02u, 0xB03u, 0x323u}) {
    EXPECT_EQ(run_words(csr_exit(csr)).exit_code, 0) << std::hex << csr;
  }
  EXPECT_GT(run_words(csr_exit(0xB00), cfg).exit_code, 0);  // cycles since reset (low byte)
  EXPECT_GT(run_words(csr_exit(0xC00), cfg).exit_code, 0);
  EXPECT_EQ(run_words(csr_exit(0xB02), cfg).exit_code, 0);
  EXPECT_EQ(run_words(csr_exit(0xC02), cfg).exit_code, 0);
  // csrw mcycle is ignored on gap8; the user view is read-only; other CSRs stay unknown.
  EXPECT_EQ(
      run_words({i_type(0xB00, 5, 1, 0, 0x73), addi(10, 0, 0), addi(17, 0, 93), kEcall}).exit_code,
      0);
  EXPECT_EQ(run_words({i_type(0xC00, 5, 1, 0, 0x73), addi(17, 0, 93), kEcall}).exit_code, 102);
  EXPECT_EQ(run_words(csr_exit(0x7C0)).exit_code, 102);
}

TEST(EmuFault, PerfCountersCountInstructions) {
  // PCER (0x7A0) = 2 (instructions), PCMR (0x7A1) = 1, 3 nops, read PCCR1 (0x781).
  std::vector<uint32_t> w = {addi(5, 0, 2),   i_type(0x7A0, 5, 1, 0, 0x73),
                             addi(5, 0, 1),   i_type(0x7A1, 5, 1, 0, 0x73),
                             addi(0, 0, 0),   addi(0, 0, 0),
                             addi(0, 0, 0),   i_type(0x781, 0, 2, 10, 0x73),
                             addi(17, 0, 93), kEcall};
  // The 3 nops only: the write that enables the counters and the reading csrr are not counted.
  EXPECT_EQ(run_words(w).exit_code, 3);
  // A disabling write is counted (the old configuration holds until the write retires):
  // enable, 2 nops, disable, then read: 2 nops + the disabling write.
  std::vector<uint32_t> d = {addi(5, 0, 2),
                             i_type(0x7A0, 5, 1, 0, 0x73),
                             addi(5, 0, 1),
                             i_type(0x7A1, 5, 1, 0, 0x73),
                             addi(0, 0, 0),
                             addi(0, 0, 0),
                             i_type(0x7A1, 0, 1, 0, 0x73),
                             addi(0, 0, 0),
                             i_type(0x781, 0, 2, 10, 0x73),
                             addi(17, 0, 93),
                             kEcall};
  EXPECT_EQ(run_words(d).exit_code, 3);
}

TEST(EmuElf, MalformedFilesAreCleanErrors) {
  Emulator emu{EmuConfig()};
  std::string err;
  std::vector<uint8_t> junk = {'n', 'o', 't', ' ', 'e', 'l', 'f'};
  EXPECT_FALSE(emu.load_elf(junk.data(), junk.size(), &err));
  EXPECT_EQ(err, "file too short for an ELF header");
  std::vector<uint8_t> h(52, 0);
  h[0] = 0x7f, h[1] = 'E', h[2] = 'L', h[3] = 'F', h[4] = 1, h[5] = 1, h[16] = 2, h[18] = 243;
  h[28] = 52, h[42] = 32, h[44] = 1;  // one program header at offset 52: past the end
  EXPECT_FALSE(emu.load_elf(h.data(), h.size(), &err));
  EXPECT_EQ(err, "program headers lie outside the file");
  h.resize(84, 0);
  h[52] = 1;                             // PT_LOAD
  h[52 + 12] = 0x00, h[52 + 15] = 0x30;  // paddr 0x30000000
  h[52 + 20] = 16;                       // memsz 16
  EXPECT_FALSE(emu.load_elf(h.data(), h.size(), &err));
  EXPECT_EQ(err, "segment at 0x30000000 (16 bytes) is not inside L2, L1 or FC memory");
  RunResult r = run_elf("/nonexistent/x.elf", EmuConfig());
  EXPECT_EQ(r.reason, StopReason::kLoadError);
  EXPECT_EQ(r.exit_code, 1);
}
