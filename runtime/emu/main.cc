// gap8-emu: runs a GAP8 ELF on the emulator. Only parses flags into an EmuConfig and
// prints what run() returns.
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
    "  -q, --quiet         no summary on stderr\n"
    "exit code: the guest's exit status, or 100 bad address, 101 misaligned, 102 illegal\n"
    "instruction, 103 stack overflow, 104 max cycles, 105 deadlock, 106 bad system call,\n"
    "107 device error, 1 unusable input file, 2 usage error\n";

bool parse_double(const char* s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s, &end);
  return end && *end == 0 && end != s;
}

bool parse_u64(const char* s, uint64_t* out) {
  char* end = nullptr;
  if (*s == '-') return false;
  *out = std::strtoull(s, &end, 0);
  return end && *end == 0 && end != s;
}

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "gap8-emu: error: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  gap8emu::EmuConfig cfg;
  cfg.echo_console = true;
  std::string elf, stats;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](const char** v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (a == "--platform") {
      if (!value(&v)) return usage_error("--platform needs a value");
      if (!gap8emu::find_platform(v)) {
        return usage_error(std::string("unknown platform '") + v + "' (expected " +
                           gap8emu::platform_names() + ")");
      }
      cfg.platform = v;
    } else if (a == "--frames" || a == "--spi-out" || a == "--device-log") {
      if (!value(&v)) return usage_error(a + " needs a path");
      (a == "--frames"    ? cfg.camera_frames_dir
       : a == "--spi-out" ? cfg.spi_out_file
                          : cfg.device_log_file) = v;
    } else if (a == "--camera-fps" || a == "--spi-mhz") {
      double d;
      if (!value(&v) || !parse_double(v, &d)) return usage_error(a + " needs a number");
      (a == "--camera-fps" ? cfg.camera_fps : cfg.spi_mhz) = d;
    } else if (a == "--fc-mhz" || a == "--cl-mhz" || a == "--hyper-mbps") {
      double d;
      if (!value(&v) || !parse_double(v, &d)) return usage_error(a + " needs a number");
      (a == "--fc-mhz" ? cfg.fc_mhz : a == "--cl-mhz" ? cfg.cl_mhz : cfg.hyper_mbps) = d;
    } else if (a == "--max-cycles") {
      if (!value(&v) || !parse_u64(v, &cfg.max_cycles)) return usage_error(a + " needs a count");
    } else if (a == "--l3") {
      if (!value(&v)) return usage_error(a + " needs a file");
      cfg.l3_file = v;
    } else if (a == "--stats") {
      if (!value(&v)) return usage_error(a + " needs a file");
      stats = v;
    } else if (a == "--trace") {
      if (!value(&v)) return usage_error(a + " needs a file");
      cfg.trace_file = v;
    } else if (a == "--itrace") {
      if (!value(&v)) return usage_error(a + " needs a file");
      cfg.itrace_file = v;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option " + a);
    } else if (elf.empty()) {
      elf = a;
    } else {
      return usage_error("more than one program given");
    }
  }
  if (elf.empty()) return usage_error("no program given");
  gap8emu::RunResult r = gap8emu::run_elf(elf, cfg);
  if (r.reason == gap8emu::StopReason::kLoadError) {
    std::fprintf(stderr, "gap8-emu: error: %s\n", r.message.c_str());
    return r.exit_code;
  }
  if (!r.message.empty()) {
    std::fprintf(stderr, "gap8-emu: %s: %s\n", gap8emu::stop_reason_name(r.reason),
                 r.message.c_str());
  }
  if (!stats.empty()) {
    FILE* f = std::fopen(stats.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "gap8-emu: error: %s: cannot write\n", stats.c_str());
      return 1;
    }
    std::string j = gap8emu::stats_json(r);
    std::fwrite(j.data(), 1, j.size(), f);
    std::fclose(f);
  }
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
