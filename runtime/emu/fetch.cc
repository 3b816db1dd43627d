// Instruction fetch timing: the core's fetch buffer and the instruction caches (icache.h).
// Code in L2 is fetched through the cache of the core's side (cluster or FC) one 16-byte
// line at a time; code in another memory is fetched without a cache at that memory's
// latency (nothing extra from the cluster's L1 or the FC's own memory).
#include <cstring>

#include "icache.h"
#include "machine.h"

namespace gap8emu {

uint64_t Machine::fetch_stall(Core& c, uint32_t pc, uint32_t len, uint32_t wlo, uint32_t wsize) {
  uint32_t lat = 1;
  if (cfg_.icache && c.freg != l2r_) {
    const Segment* s = bus_.find(pc);
    if (s && s->mem && !s->mem->banked(c.fc)) lat = s->mem->latency(c.fc);
  }
  if (!cfg_.icache || (c.freg != l2r_ && lat <= 1)) {  // fetch costs nothing in this window
    c.fline = c.fbase, c.fspan = c.fsize;
    return 0;
  }
  const uint32_t first = pc & ~(kIcacheLine - 1), last = (pc + len - 1) & ~(kIcacheLine - 1);
  uint64_t stall = 0;
  for (uint32_t line = first;; line += kIcacheLine) {
    if (line - wlo >= wsize || c.fspan != kIcacheLine) {
      if (c.freg == l2r_) {
        Icache& ic = ic_->of(c);
        const uint64_t before = ic.refills(c.id);
        stall += ic.fetch(c.id, line, c.cycle + stall);
        c.icache_misses += ic.refills(c.id) - before;
      } else {
        stall += lat - 1;
      }
    }
    if (line == last) break;
  }
  c.fline = last, c.fspan = kIcacheLine;
  c.stall[kStallIcache] += stall;
  return stall;
}

const Icache* Machine::fetch_cache(const Core& c) const {
  return cfg_.icache && c.freg == l2r_ ? &ic_->of(c) : nullptr;
}

// fetch_stall() for a core running ahead (exec.cc): the cluster's cache is shared, so the
// cache is only looked at (a hit changes nothing); false, with nothing changed, when the
// fetch would refill a line.
bool Machine::fetch_ahead(Core& c, uint32_t pc, uint32_t len, uint32_t wlo, uint32_t wsize,
                          uint64_t* out) {
  uint32_t lat = 1;
  if (cfg_.icache && c.freg != l2r_) {
    const Segment* s = bus_.find(pc);
    if (s && s->mem && !s->mem->banked(c.fc)) lat = s->mem->latency(c.fc);
  }
  *out = 0;
  if (!cfg_.icache || (c.freg != l2r_ && lat <= 1)) {
    c.fline = c.fbase, c.fspan = c.fsize;
    return true;
  }
  const uint32_t first = pc & ~(kIcacheLine - 1), last = (pc + len - 1) & ~(kIcacheLine - 1);
  uint64_t stall = 0;
  for (uint32_t line = first;; line += kIcacheLine) {
    if (line - wlo >= wsize || c.fspan != kIcacheLine) {
      if (c.freg == l2r_) {
        uint64_t s = 0;
        if (!ic_->of(c).look(line, c.cycle + stall, &s)) return false;
        stall += s;
      } else {
        stall += lat - 1;
      }
    }
    if (line == last) break;
  }
  c.fline = last, c.fspan = kIcacheLine;
  c.stall[kStallIcache] += stall;
  *out = stall;
  return true;
}

bool Machine::wide_insn_at(const Core& c, uint32_t a) const {
  uint16_t h = 0;
  const uint32_t off = a - c.fbase;  // wraps below the region: then off >= fsize
  if (c.freg && off < c.fsize && c.fsize - off >= 2) {
    std::memcpy(&h, c.freg->mem.data() + off, 2);
  } else if (!peek(a, &h, 2)) {
    return false;  // the fetch of the target faults
  }
  return (h & 3) == 3;
}

}  // namespace gap8emu
