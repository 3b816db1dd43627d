// gap8-emu: runs a GAP8 ELF on the emulator. Only parses flags into an EmuConfig and
// prints what run() returns.
#include <cctype>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "emulator.h"
#include "platform.h"

namespace {

const char kUsage[] =
    "usage: gap8-emu [options] PROGRAM.elf\n"
    "  --platform NAME     gap8 (default) or pulp-open\n"
    "  --fc-mhz F          FC clock in MHz (default 250)\n"
    "  --cl-mhz F          cluster clock in MHz (default 175)\n"
    "  --hyper-mbps F      HyperBus bandwidth in MB/s (default 333)\n"
    "  --l3 FILE           HyperRAM content (up to 8 MB, offset 0 = byte 0)\n"
    "  --max-cycles N      stop after N FC cycles of simulated time (default 4000000000, 0 = "
    "none)\n"
    "  --stats FILE.json   write statistics (cores, stalls, regions)\n"
    "  --trace FILE.json   write a Chrome trace-event timeline (opens in Perfetto)\n"
    "  --itrace FILE       write one line per executed instruction\n"
    "  --frames DIR        HiMax camera: 324x244 PGM frames, one per capture, in order\n"
    "  --camera-fps F      camera frame rate, up to 60 (default 60)\n"
    "  --spi-out FILE      record the bytes sent on SPI master 0 (TX)\n"
    "  --spi-mhz F         SPI clock in MHz (default 10)\n"
    "  --device-log FILE   one line per camera capture and SPI send (FC cycles)\n"
    "  --no-icache         instruction fetch is free (no instruction-cache model)\n"
    "  -q, --quiet         no summary on stderr\n"
    "  --                  the next argument is the program, even if it starts with -\n"
    "exit code: the guest's exit status, or 100 bad address, 101 misaligned, 102 illegal\n"
    "instruction, 103 stack overflow, 104 max cycles, 105 deadlock, 106 bad system call,\n"
    "107 device error, 1 unusable input or output file, 2 usage error\n";

// A number as a whole argument: no leading blank, nothing after it.
bool parse_double(const char* s, double* out) {
  if (*s == 0 || std::isspace(static_cast<unsigned char>(*s))) return false;
  char* end = nullptr;
  *out = std::strtod(s, &end);
  return *end == 0;
}

// A decimal count that fits 64 bits: no sign, no blank, no base prefix.
bool parse_u64(const char* s, uint64_t* out) {
  if (!std::isdigit(static_cast<unsigned char>(*s))) return false;
  char* end = nullptr;
  errno = 0;
  *out = std::strtoull(s, &end, 10);
  return *end == 0 && errno != ERANGE;
}

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "gap8-emu: error: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

// The options that take a path (never empty: an empty path in EmuConfig means none) and
// those that take a number; each path is opened by the emulator before the run.
struct PathOption {
  const char* name;
  const char* needs;  // the usage error when the value is missing
  std::string gap8emu::EmuConfig::*field;
};
const PathOption kPathOptions[] = {
    {"--frames", "a path", &gap8emu::EmuConfig::camera_frames_dir},
    {"--spi-out", "a path", &gap8emu::EmuConfig::spi_out_file},
    {"--device-log", "a path", &gap8emu::EmuConfig::device_log_file},
    {"--l3", "a file", &gap8emu::EmuConfig::l3_file},
    {"--stats", "a file", &gap8emu::EmuConfig::stats_file},
    {"--trace", "a file", &gap8emu::EmuConfig::trace_file},
    {"--itrace", "a file", &gap8emu::EmuConfig::itrace_file},
};

struct NumberOption {
  const char* name;
  double gap8emu::EmuConfig::*field;
};
const NumberOption kNumberOptions[] = {
    {"--fc-mhz", &gap8emu::EmuConfig::fc_mhz},
    {"--cl-mhz", &gap8emu::EmuConfig::cl_mhz},
    {"--hyper-mbps", &gap8emu::EmuConfig::hyper_mbps},
    {"--camera-fps", &gap8emu::EmuConfig::camera_fps},
    {"--spi-mhz", &gap8emu::EmuConfig::spi_mhz},
};

}  // namespace

int main(int argc, char** argv) {
  gap8emu::EmuConfig cfg;
  cfg.echo_console = true;
  std::string elf;
  bool have_elf = false, quiet = false, options_done = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    const PathOption* po = nullptr;
    const NumberOption* no = nullptr;
    for (const PathOption& o : kPathOptions) po = a == o.name ? &o : po;
    for (const NumberOption& o : kNumberOptions) no = a == o.name ? &o : no;
    if (options_done || a.empty() || a[0] != '-') {
      if (have_elf) return usage_error("more than one program given");
      elf = a, have_elf = true;
      continue;
    }
    if (a == "--") {
      options_done = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (a == "--no-icache") {
      cfg.icache = false;
    } else if (po) {
      if (!v || !*v) return usage_error(a + " needs " + po->needs);
      cfg.*(po->field) = v, ++i;
    } else if (no) {
      if (!v || !parse_double(v, &(cfg.*(no->field)))) return usage_error(a + " needs a number");
      ++i;
    } else if (a == "--max-cycles") {
      if (!v || !parse_u64(v, &cfg.max_cycles)) return usage_error(a + " needs a count");
      ++i;
    } else if (a == "--platform") {
      if (!v) return usage_error("--platform needs a value");
      if (!gap8emu::find_platform(v)) {
        return usage_error(std::string("unknown platform '") + v + "' (expected " +
                           gap8emu::platform_names() + ")");
      }
      cfg.platform = v, ++i;
    } else {
      return usage_error("unknown option " + a);
    }
  }
  if (!have_elf) return usage_error("no program given");
  // Option values out of range (exit 2) and unusable files (exit 1) come back from the
  // emulator, which checks them all before the run.
  const gap8emu::RunResult r = gap8emu::run_elf(elf, cfg);
  const std::string line = gap8emu::stop_line(r);
  if (!line.empty()) std::fprintf(stderr, "%s\n", line.c_str());
  if (r.reason == gap8emu::StopReason::kLoadError || r.reason == gap8emu::StopReason::kUsageError)
    return r.exit_code;
  if (!quiet) {
    const auto& s = r.stats;
    std::fprintf(stderr,
                 "gap8-emu: %s, exit %d: %" PRIu64 " FC cycles (%.6g s), %" PRIu64
                 " cluster cycles, %" PRIu64 " instructions\n",
                 gap8emu::stop_reason_name(r.reason), r.exit_code, s.fc_cycles, s.seconds,
                 s.cl_cycles, s.instructions);
    for (const auto& c : s.cores) {
      if (!c.started) continue;
      std::fprintf(stderr, "  %-4s %12" PRIu64 " cycles %12" PRIu64 " instructions\n",
                   c.name.c_str(), c.cycles, c.instructions);
    }
  }
  return r.exit_code;
}
