#include "icache.h"

#include <algorithm>

#include "address_map.h"

namespace gap8emu {

Icache::Icache(uint32_t sets, uint32_t ways, uint32_t refill)
    : sets_(sets), ways_(ways), refill_(refill), way_(sets * ways), next_(sets, 0) {}

const Icache::Way* Icache::find(uint32_t line) const {
  const Way* w = &way_[(line % sets_) * ways_];
  for (uint32_t i = 0; i < ways_; ++i) {
    if (w[i].tag == line) return &w[i];
  }
  return nullptr;
}

uint64_t Icache::probe(uint32_t addr, uint64_t now) const {
  const uint32_t line = addr / kIcacheLine;
  const Way* w = enabled_ ? find(line) : nullptr;
  if (w) return w->ready > now ? w->ready - now : 0;
  return std::max(now, port_free_) + refill_ - now;
}

uint64_t Icache::fetch(int core, uint32_t addr, uint64_t now) {
  const uint32_t line = addr / kIcacheLine;
  if (enabled_) {
    if (const Way* w = find(line)) return w->ready > now ? w->ready - now : 0;
  }
  if (on_change) on_change(owner);
  const uint64_t ready = std::max(now, port_free_) + refill_;
  port_free_ = ready;
  if (core >= 0 && core < kNumCores) refills_[core]++;
  if (enabled_) {
    const uint32_t set = line % sets_;
    Way& w = way_[set * ways_ + next_[set]];
    next_[set] = static_cast<uint8_t>((next_[set] + 1) % ways_);
    w.tag = line;
    w.ready = ready;
  }
  return ready - now;
}

void Icache::flush() {
  if (on_change) on_change(owner);
  for (Way& w : way_) w = Way{};
  std::fill(next_.begin(), next_.end(), 0);
}

void Icache::flush_line(uint32_t addr) {
  const uint32_t line = addr / kIcacheLine;
  Way* w = &way_[(line % sets_) * ways_];
  if (on_change) on_change(owner);
  for (uint32_t i = 0; i < ways_; ++i) {
    if (w[i].tag == line) w[i] = Way{};
  }
}

IcacheCtrl::IcacheCtrl(const DeviceEnv& env)
    : Device(env),
      cluster_(kIcacheClusterSets, kIcacheWays, env.tm->icache_refill_cl),
      fc_(kIcacheFcSets, kIcacheWays, env.tm->icache_refill_fc) {
  fc_.set_enabled(true);
}

Acc IcacheCtrl::read(Access&, uint32_t, uint32_t off, uint32_t* val) {
  *val = off == kReg_CL_ICACHE_ENABLE ? enable_ : other_.get(off);
  return Acc::kOk;
}

Acc IcacheCtrl::write(Access&, uint32_t, uint32_t off, uint32_t val) {
  if (off == kReg_CL_ICACHE_ENABLE) {
    enable_ = val;
    cluster_.set_enabled(val != 0);  // one bit per bank on the chip; the model has one bank
  } else if (off == kReg_CL_ICACHE_FLUSH || off == kReg_CL_ICACHE_FLUSH_LINE) {
    if (off == kReg_CL_ICACHE_FLUSH)
      cluster_.flush();
    else
      cluster_.flush_line(val);
    for (int i = 0; i < kClusterCores; ++i) host_.core(i).clear_fetch_buffer();
  } else {
    other_.set(off, val);
  }
  return Acc::kOk;
}

std::unique_ptr<Device> make_icache_ctrl(const DeviceEnv& env) {
  return std::make_unique<IcacheCtrl>(env);
}

}  // namespace gap8emu
