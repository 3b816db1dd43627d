// The instruction caches (GAP8.md, chip table): the cluster's, shared by the 8 cores (64 sets
// x 4 ways x 16 B), and the FC's own (16 sets x 4 ways x 16 B), both refilled from L2, and
// the cluster cache's control block (CL_ICACHE: enable, flush, flush of one line).
//
// Model. A fetch looks up the 16-byte line; a hit costs nothing; a miss refills the line
// from L2 in Timing::icache_refill cycles through one refill port, so a miss while another
// refill is in flight waits for the port (one refill at a time), and a core that wants a
// line whose refill is in flight waits for that refill only (one refill serves every core).
// Cores that hit go on meanwhile. The refill takes the ways of a set in turn (round robin):
// a hit changes nothing, so the cache's state is a function of the ordered sequence of
// refills and flushes alone. Disabled, every fetch of a line is a refill that is not kept.
// Only timing is modelled: the bytes of an instruction always come from memory.
//
// Shared state. The cluster cache is shared by the cluster cores: fetch() must be called in
// global time order (equal times in core index order), as the scheduler runs the cores.
// Each core keeps the line it fetched last (Core::fline, its fetch buffer); only fetches
// outside it reach the cache, so those are the only shared fetches (docs/emulator.md).
#ifndef GAP8EMU_ICACHE_H
#define GAP8EMU_ICACHE_H

#include <cstdint>
#include <vector>

#include "device.h"
#include "stub_regs.h"

namespace gap8emu {

constexpr uint32_t kIcacheLine = 16;
constexpr uint32_t kIcacheWays = 4, kIcacheClusterSets = 64, kIcacheFcSets = 16;

class Icache {
 public:
  // sets: a power of two; kIcacheWays ways.
  Icache(uint32_t sets, uint32_t refill);
  // The stall, in cycles of the cache's clock, of a fetch of the line holding addr by core
  // at cycle now; counts the refill on that core when it starts one.
  uint64_t fetch(int core, uint32_t addr, uint64_t now);
  // Whether a fetch of the line holding addr at cycle now hits with nothing to wait for
  // (then fetch() would change nothing and return 0): the interpreter's fast path.
  bool hit(uint32_t addr, uint64_t now) const {
    const uint32_t line = addr / kIcacheLine;
    const uint32_t* t = &tag_[(line & set_mask_) * kIcacheWays];
    const bool in = (t[0] == line) | (t[1] == line) | (t[2] == line) | (t[3] == line);
    return in && (now >= port_free_ || ready_[find(line)] <= now);  // no refill in flight
  }
  // What fetch() would answer, without changing anything; whether the line is there.
  uint64_t probe(uint32_t addr, uint64_t now) const;
  bool hits(uint32_t addr) const { return enabled_ && find(addr / kIcacheLine) >= 0; }
  // A hit's stall (what fetch() answers for it), false for a miss: one lookup, no change.
  bool look(uint32_t addr, uint64_t now, uint64_t* stall) const {
    const int w = enabled_ ? find(addr / kIcacheLine) : -1;
    if (w < 0) return false;
    *stall = ready_[w] > now ? ready_[w] - now : 0;
    return true;
  }
  // Called before the cache's state changes (a refill, a flush, enabling), for a scheduler
  // whose cores may have looked at the state before.
  void (*on_change)(void*) = nullptr;
  void* owner = nullptr;
  void flush();
  void flush_line(uint32_t addr);
  // Disabled, the cache is empty and keeps nothing.
  void set_enabled(bool on) {
    if (on != enabled_) flush();  // calls on_change
    enabled_ = on;
  }
  bool enabled() const { return enabled_; }
  uint64_t refills(int core) const { return core < kNumCores ? refills_[core] : 0; }
  uint32_t sets() const { return set_mask_ + 1; }
  // Changes with every change of the lines held (refill, flush, enable).
  uint64_t epoch() const { return epoch_; }

 private:
  static constexpr uint32_t kInvalid = 0xffffffffu;
  // The way of the set of line that holds it (an index into tag_ / ready_), or -1.
  int find(uint32_t line) const {
    const uint32_t i = (line & set_mask_) * kIcacheWays;
    const uint32_t* t = &tag_[i];
    return t[0] == line   ? static_cast<int>(i)
           : t[1] == line ? static_cast<int>(i + 1)
           : t[2] == line ? static_cast<int>(i + 2)
           : t[3] == line ? static_cast<int>(i + 3)
                          : -1;
  }

  uint32_t set_mask_, refill_;
  bool enabled_ = false;
  std::vector<uint32_t> tag_;    // per way: the line (addr >> 4), kInvalid when empty
  std::vector<uint64_t> ready_;  // per way: the cycle the line's refill completes
  std::vector<uint8_t> next_;    // per set: the way the next refill takes (round robin)
  uint64_t port_free_ = 0;       // first cycle the refill port is free (no refill after it)
  uint64_t epoch_ = 0;
  uint64_t refills_[kNumCores] = {};
};

// The control block of the cluster cache (CL_ICACHE) and the two caches. The FC's cache is
// enabled from reset (the boot code enables it; its control block is not modelled).
class IcacheCtrl : public Device {
 public:
  explicit IcacheCtrl(const DeviceEnv& env);
  Icache& cluster() { return cluster_; }
  Icache& fc() { return fc_; }
  Icache& of(const Core& c) { return c.fc ? fc_ : cluster_; }
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  Icache cluster_, fc_;
  uint32_t enable_ = 0;
  StubWords other_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_ICACHE_H
