// Public API of the GAP8 ISA emulator: run an ELF in-process and get the exit code, the
// console text and the statistics. Kept small and stable; everything else is internal.
#ifndef GAP8EMU_EMULATOR_H
#define GAP8EMU_EMULATOR_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gap8emu {

// Why a run stopped. Each cause has its own process exit code (exit_code_of()).
enum class StopReason {
  kExit,                // guest exit (exit register or ecall exit): exit code = status & 0xff
  kLoadError,           // an input or output file unusable (ELF, --l3, --trace ...): 1
  kUsageError,          // an option's value out of its range (EmuConfig): 2
  kBadAddress,          // access outside any memory or device: 100
  kMisaligned,          // misaligned access where the core traps (devices): 101
  kIllegalInstruction,  // no encoding matches, reserved form, unknown CSR: 102
  kStackOverflow,       // sp below the core's stack limit: 103
  kMaxCycles,           // simulated time passed --max-cycles FC cycles: 104
  kDeadlock,            // every started core asleep with nothing pending: 105
  kBadSyscall,          // ecall other than write/exit, ebreak: 106
  kDeviceError,         // device misuse (DMA outside memory, uDMA queue overflow ...): 107
};
int exit_code_of(StopReason reason, int guest_status);
const char* stop_reason_name(StopReason reason);

struct EmuConfig {
  std::string platform = "gap8";        // gap8 | pulp-open
  double fc_mhz = 250.0;                // FC (and SoC) clock
  double cl_mhz = 175.0;                // cluster clock
  double hyper_mbps = 333.0;            // HyperBus bandwidth, MB/s (paper figure)
  uint64_t max_cycles = 4000000000ull;  // in FC cycles of simulated time; 0 = no limit
  std::string l3_file;                  // HyperRAM image (offset 0 = byte 0), optional
  std::vector<uint8_t> l3_data;         // or the image itself (used when l3_file is empty)
  bool echo_console = false;            // also print console lines to stdout as they come
  std::string trace_file;               // Chrome trace-event JSON timeline, optional
  std::string itrace_file;              // one line per executed instruction, optional
  std::string stats_file;               // the stats_json() document, written when run() ends
  // Application devices (camera.h, spi.h; docs/app.md).
  std::string camera_frames_dir;  // folder of 324x244 PGM frames; empty: no camera
  double camera_fps = 60.0;       // frame period of the HiMax sensor, up to 60 fps
  std::string spi_out_file;       // every byte sent on SPI master 0's TX channel
  double spi_mhz = 10.0;          // SPI clock to the MCU
  std::string device_log_file;    // one line per capture and SPI send, FC cycle stamps
  bool icache = true;             // false: instruction fetch is free (--no-icache)
};

// Stall causes, in the order of CoreStats::stalls.
enum StallCause {
  kStallLoadUse,
  kStallBranch,
  kStallBankConflict,
  kStallDmaWait,
  kStallBarrierWait,
  kStallEventWait,
  kStallL2Access,
  kStallMulDiv,
  kStallCsr,
  kStallPeriph,
  kStallMisaligned,
  kStallIcache,  // waiting for an instruction-cache refill (or a fetch from slow memory)
  kNumStallCauses
};
const char* stall_cause_name(int cause);

struct CoreStats {
  std::string name;  // "cl0".."cl7", "fc"
  uint32_t hartid = 0;
  bool started = false;
  uint64_t cycles = 0;  // in the core's clock domain, sleeps included
  uint64_t instructions = 0;
  uint64_t stalls[kNumStallCauses] = {};
  uint64_t loads = 0, stores = 0, branches = 0, taken_branches = 0, jumps = 0;
  uint64_t compressed = 0;
  uint64_t icache_misses = 0;  // refills this core started (performance event 4)
};

struct RegionStats {
  uint32_t id = 0;
  std::string name;
  uint64_t count = 0;      // completed occurrences (first begin .. last end)
  uint64_t fc_cycles = 0;  // wall clock, summed over occurrences
  uint64_t cl_cycles = 0;
  double seconds = 0;
  std::vector<CoreStats> cores;  // only the cores that entered the region
};

struct RunStats {
  std::string platform;
  double fc_mhz = 0, cl_mhz = 0;
  uint64_t fc_cycles = 0, cl_cycles = 0;  // simulated time at the end, per domain
  double seconds = 0;
  uint64_t instructions = 0;         // all cores
  std::vector<CoreStats> cores;      // cl0..cl7, fc
  std::vector<RegionStats> regions;  // by id
  uint64_t dma_transfers = 0, dma_bytes = 0, udma_transfers = 0, udma_bytes = 0;
};

struct RunResult {
  StopReason reason = StopReason::kExit;
  int exit_code = 0;     // process exit code, exit_code_of(reason, guest_status)
  int guest_status = 0;  // status given by the guest on kExit
  std::string message;   // fault message (core, PC, instruction, reason); empty on exit
  std::string console;   // everything the guest printed
  RunStats stats;
};

class Machine;

// The lower-level interface: load, poke, run, inspect.
class Emulator {
 public:
  explicit Emulator(const EmuConfig& config);
  ~Emulator();
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  // False if the configuration was rejected: an option's value (kUsageError) or a file
  // (kLoadError, every file of the configuration is opened here, before the run).
  bool ok(std::string* err) const;
  StopReason error_reason() const;  // after ok() is false
  bool load_elf_file(const std::string& path, std::string* err);
  bool load_elf(const uint8_t* bytes, size_t size, std::string* err);
  // Raw bytes into memory (L2, L1 or FC memory), and the FC start PC: for tests.
  bool load_raw(uint32_t addr, const std::vector<uint8_t>& bytes, std::string* err);
  void set_entry(uint32_t pc);
  RunResult run();

  // Inspection after (or before) run(). core: 0..7 cluster, 8 FC.
  uint32_t reg(int core, int r) const;
  void set_reg(int core, int r, uint32_t v);
  bool read_mem(uint32_t addr, void* out, size_t size) const;

 private:
  std::unique_ptr<Machine> m_;
};

// Runs an ELF to completion; a rejected configuration or program comes back as kUsageError
// or kLoadError with the message.
RunResult run_elf(const std::string& path, const EmuConfig& config);

// The line gap8-emu prints on stderr for a result (no newline): "gap8-emu: error: ..." for a
// rejected configuration or program, "gap8-emu: REASON: ..." for a fault, empty otherwise.
std::string stop_line(const RunResult& result);

// The --stats JSON document.
std::string stats_json(const RunResult& result);

}  // namespace gap8emu

#endif  // GAP8EMU_EMULATOR_H
