// The --stats JSON document: run summary, per-core figures, per-region figures.
#include <cinttypes>
#include <cstdio>
#include <string>

#include "emulator.h"

namespace gap8emu {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char ch : s) {
    unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      o += '\\', o += ch;
    } else if (u < 0x20 || u >= 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", u);
      o += b;
    } else {
      o += ch;
    }
  }
  return o;
}

std::string u64(uint64_t v) {
  return std::to_string(v);
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string core_json(const CoreStats& c, const std::string& ind) {
  std::string s = ind + "{\"name\": \"" + c.name + "\", \"hartid\": " + u64(c.hartid) +
                  ", \"started\": " + (c.started ? "true" : "false") +
                  ", \"cycles\": " + u64(c.cycles) + ", \"instructions\": " + u64(c.instructions) +
                  ",\n" + ind + " \"stalls\": {";
  for (int k = 0; k < kNumStallCauses; ++k) {
    s += std::string(k ? ", " : "") + "\"" + stall_cause_name(k) + "\": " + u64(c.stalls[k]);
  }
  s += "},\n" + ind + " \"loads\": " + u64(c.loads) + ", \"stores\": " + u64(c.stores) +
       ", \"branches\": " + u64(c.branches) + ", \"taken_branches\": " + u64(c.taken_branches) +
       ", \"jumps\": " + u64(c.jumps) + ", \"compressed\": " + u64(c.compressed) +
       ", \"icache_misses\": " + u64(c.icache_misses) + "}";
  return s;
}

}  // namespace

std::string stats_json(const RunResult& r) {
  const RunStats& s = r.stats;
  std::string o = "{\n";
  o += "  \"platform\": \"" + esc(s.platform) + "\",\n";
  o += "  \"stop\": \"" + std::string(stop_reason_name(r.reason)) + "\",\n";
  o += "  \"exit_code\": " + std::to_string(r.exit_code) + ",\n";
  o += "  \"guest_status\": " + std::to_string(r.guest_status) + ",\n";
  o += "  \"message\": \"" + esc(r.message) + "\",\n";
  o += "  \"fc\": {\"mhz\": " + num(s.fc_mhz) + ", \"cycles\": " + u64(s.fc_cycles) + "},\n";
  o += "  \"cluster\": {\"mhz\": " + num(s.cl_mhz) + ", \"cycles\": " + u64(s.cl_cycles) + "},\n";
  o += "  \"seconds\": " + num(s.seconds) + ",\n";
  o += "  \"instructions\": " + u64(s.instructions) + ",\n";
  o += "  \"dma\": {\"transfers\": " + u64(s.dma_transfers) + ", \"bytes\": " + u64(s.dma_bytes) +
       "},\n";
  o += "  \"udma\": {\"transfers\": " + u64(s.udma_transfers) +
       ", \"bytes\": " + u64(s.udma_bytes) + "},\n";
  o += "  \"cores\": [\n";
  for (size_t i = 0; i < s.cores.size(); ++i) {
    o += core_json(s.cores[i], "    ") + (i + 1 < s.cores.size() ? ",\n" : "\n");
  }
  o += "  ],\n  \"regions\": [\n";
  for (size_t i = 0; i < s.regions.size(); ++i) {
    const RegionStats& g = s.regions[i];
    o += "    {\"id\": " + u64(g.id) + ", \"name\": \"" + esc(g.name) +
         "\", \"count\": " + u64(g.count) + ", \"fc_cycles\": " + u64(g.fc_cycles) +
         ", \"cl_cycles\": " + u64(g.cl_cycles) + ", \"seconds\": " + num(g.seconds) +
         ",\n     \"cores\": [\n";
    for (size_t k = 0; k < g.cores.size(); ++k) {
      o += core_json(g.cores[k], "       ") + (k + 1 < g.cores.size() ? ",\n" : "\n");
    }
    o += "     ]}" + std::string(i + 1 < s.regions.size() ? ",\n" : "\n");
  }
  o += "  ]\n}\n";
  return o;
}

}  // namespace gap8emu
