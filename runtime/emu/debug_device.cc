#include "debug_device.h"

#include <cstring>

#include "address_map.h"

namespace gap8emu {

Acc DebugDevice::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  Core& c = a.core;
  if (off == kReg_DEBUG_REGION_NAME) {
    name_ptr_ = val;
    return Acc::kOk;
  }
  if (off == kReg_DEBUG_STACK_LIMIT) {
    c.stack_limit = val;
    return Acc::kOk;
  }
  // A region starts after the marker store that begins it and ends before the store that
  // ends it; *a.cyc (this store's cycles so far) includes the window latency, c.stall too.
  Core::Snap now = {c.cycle,    c.instret, {},      c.loads,      c.stores,
                    c.branches, c.taken,   c.jumps, c.compressed, c.icache_misses};
  std::memcpy(now.stall, c.stall, sizeof now.stall);
  uint64_t tick = c.cycle * c.period;
  if (off == kReg_DEBUG_REGION_BEGIN) {
    now.cycle += *a.cyc;
    now.instret += 1;
    tick = now.cycle * c.period;
    Rec& rec = regions_[val];
    if (rec.name.empty()) {
      for (uint32_t i = 0; i < 64; ++i) {
        char ch;
        if (!host_.peek(name_ptr_ + i, &ch, 1) || ch == 0) break;
        rec.name += ch;
      }
      if (rec.name.empty()) rec.name = "region" + std::to_string(val);
    }
    if (c.open_regions.count(val)) return Acc::kOk;  // nested begin of one id on one core
    if (rec.active++ == 0) rec.start_tick = tick;
    c.open_regions[val] = now;
    return Acc::kOk;
  }
  if (off == kReg_DEBUG_REGION_END) {
    auto it = c.open_regions.find(val);
    if (it == c.open_regions.end()) return Acc::kOk;
    now.stores -= 1;
    now.stall[kStallPeriph] -= a.latency_stall;
    const Core::Snap& s = it->second;
    Rec& rec = regions_[val];
    CoreStats& cs = rec.cores[c.id];
    cs.name = host_.core_name(c.id);
    cs.hartid = c.hartid;
    cs.started = true;
    cs.cycles += c.cycle - s.cycle;
    cs.instructions += c.instret - s.instret;
    cs.stores += now.stores - s.stores;
    for (int k = 0; k < kNumStallCauses; ++k) cs.stalls[k] += now.stall[k] - s.stall[k];
    cs.loads += c.loads - s.loads;
    cs.branches += c.branches - s.branches;
    cs.taken_branches += c.taken - s.taken;
    cs.jumps += c.jumps - s.jumps;
    cs.compressed += c.compressed - s.compressed;
    cs.icache_misses += c.icache_misses - s.icache_misses;
    c.open_regions.erase(it);
    if (--rec.active == 0) {
      rec.wall_ticks += tick - rec.start_tick;
      rec.count++;
      if (host_.tracing()) {
        host_.trace(30, rec.name.c_str(), rec.start_tick, tick, "\"id\":" + std::to_string(val));
      }
    }
  }
  return Acc::kOk;
}

void DebugDevice::add_stats(RunStats* s) const {
  const Clocks& k = env_.clocks;
  std::vector<RegionStats>& out = s->regions;
  for (const auto& kv : regions_) {
    RegionStats rs;
    rs.id = kv.first;
    rs.name = kv.second.name;
    rs.count = kv.second.count;
    rs.fc_cycles = kv.second.wall_ticks / k.fc_period;
    rs.cl_cycles = kv.second.wall_ticks / k.cl_period;
    rs.seconds = static_cast<double>(kv.second.wall_ticks) / static_cast<double>(k.ticks_per_sec);
    for (const auto& cs : kv.second.cores) rs.cores.push_back(cs.second);
    out.push_back(rs);
  }
}

std::unique_ptr<Device> make_debug_device(const DeviceEnv& env) {
  return std::make_unique<DebugDevice>(env);
}

}  // namespace gap8emu
