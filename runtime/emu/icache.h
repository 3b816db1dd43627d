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
  Icache(uint32_t sets, uint32_t ways, uint32_t refill);
  // The stall, in cycles of the cache's clock, of a fetch of the line holding addr by core
  // at cycle now; counts the refill on that core when it starts one.
  uint64_t fetch(int core, uint32_t addr, uint64_t now);
  // What fetch() would answer, without changing anything; whether the line is there.
  uint64_t probe(uint32_t addr, uint64_t now) const;
  bool hits(uint32_t addr) const { return enabled_ && find(addr / kIcacheLine); }
  // A hit's stall (what fetch() answers for it), false for a miss: one lookup, no change.
  bool look(uint32_t addr, uint64_t now, uint64_t* stall) const {
    if (!enabled_) return false;
    const uint32_t line = addr / kIcacheLine;
    const Way* w = &way_[(line % sets_) * ways_];
    for (uint32_t i = 0; i < ways_; ++i) {
      if (w[i].tag == line) return *stall = w[i].ready > now ? w[i].ready - now : 0, true;
    }
    return false;
  }
  // Called before the cache's state changes (a refill, a flush, enabling): cores that ran
  // ahead looked at the state before (machine.cc).
  void (*on_change)(void*) = nullptr;
  void* owner = nullptr;
  void flush();
  void flush_line(uint32_t addr);
  void set_enabled(bool on) {
    if (on != enabled_ && on_change) on_change(owner);
    enabled_ = on;
  }
  bool enabled() const { return enabled_; }
  uint64_t refills(int core) const { return core < kNumCores ? refills_[core] : 0; }
  uint32_t sets() const { return sets_; }
  uint32_t ways() const { return ways_; }

 private:
  struct Way {
    uint32_t tag = kInvalid;  // line address (addr >> 4)
    uint64_t ready = 0;       // cycle the refill of the line completes
  };
  static constexpr uint32_t kInvalid = 0xffffffffu;
  const Way* find(uint32_t line) const;

  uint32_t sets_, ways_, refill_;
  bool enabled_ = false;
  std::vector<Way> way_;       // sets_ x ways_
  std::vector<uint8_t> next_;  // per set: the way the next refill takes
  uint64_t port_free_ = 0;     // first cycle the refill port is free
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
