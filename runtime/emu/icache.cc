#include "icache.h"

#include <algorithm>

#include "address_map.h"

namespace gap8emu {

Icache::Icache(uint32_t sets, uint32_t refill)
    : set_mask_(sets - 1),
      refill_(refill),
      tag_(sets * kIcacheWays, kInvalid),
      ready_(sets * kIcacheWays, 0),
      next_(sets, 0) {}

uint64_t Icache::probe(uint32_t addr, uint64_t now) const {
  const int w = enabled_ ? find(addr / kIcacheLine) : -1;
  if (w >= 0) return ready_[w] > now ? ready_[w] - now : 0;
  return std::max(now, port_free_) + refill_ - now;
}

uint64_t Icache::fetch(int core, uint32_t addr, uint64_t now) {
  const uint32_t line = addr / kIcacheLine;
  if (enabled_) {
    const int w = find(line);
    if (w >= 0) return ready_[w] > now ? ready_[w] - now : 0;
  }
  if (on_change) on_change(owner);
  const uint64_t ready = std::max(now, port_free_) + refill_;
  port_free_ = ready;
  if (core >= 0 && core < kNumCores) refills_[core]++;
  if (enabled_) {
    const uint32_t set = line & set_mask_;
    const uint32_t w = set * kIcacheWays + next_[set];
    next_[set] = static_cast<uint8_t>((next_[set] + 1) % kIcacheWays);
    tag_[w] = line;
    ready_[w] = ready;
    epoch_++;
  }
  return ready - now;
}

void Icache::flush() {
  if (on_change) on_change(owner);
  epoch_++;
  std::fill(tag_.begin(), tag_.end(), kInvalid);
  std::fill(next_.begin(), next_.end(), 0);
}

void Icache::flush_line(uint32_t addr) {
  const int w = find(addr / kIcacheLine);
  if (on_change) on_change(owner);
  if (w >= 0) tag_[w] = kInvalid, epoch_++;
}

IcacheCtrl::IcacheCtrl(const DeviceEnv& env)
    : Device(env),
      cluster_(kIcacheClusterSets, env.tm->icache_refill_cl),
      fc_(kIcacheFcSets, env.tm->icache_refill_fc) {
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
  } else {
    other_.set(off, val);
  }
  return Acc::kOk;
}

std::unique_ptr<Device> make_icache_ctrl(const DeviceEnv& env) {
  return std::make_unique<IcacheCtrl>(env);
}

}  // namespace gap8emu
