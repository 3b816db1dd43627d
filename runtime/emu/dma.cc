// The cluster DMA (mchan): transfer ids, command words (v6 on GAP8, v7 on pulp-open), one
// engine serving transfers in order, queue-depth stalls, completion events. Bandwidth and
// latency follow the measured figures of GAP8.md (see Timing).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "machine.h"

namespace gap8emu {
namespace {

constexpr int kPerCoreQueue = 2;
constexpr int kGlobalQueue = 8;

struct CmdFields {
  uint32_t len;
  bool to_l1, two_d, event;
};

CmdFields parse_cmd(uint32_t w, int version) {
  CmdFields f;
  if (version == 6) {
    f.len = w & 0xffff;
    f.to_l1 = (w >> 16) & 1;
    f.two_d = (w >> 18) & 1;
    f.event = (w >> 19) & 1;
  } else {
    f.len = w & 0x1ffff;
    f.to_l1 = (w >> 17) & 1;
    f.two_d = (w >> 19) & 1;
    f.event = (w >> 20) & 1;
  }
  return f;
}

}  // namespace

int Machine::dma_alloc_tid() {
  for (int t = 0; t < 16; ++t) {
    if (!((dma_allocated_ >> t) & 1)) {
      dma_allocated_ |= 1u << t;
      return t;
    }
  }
  return -1;
}

Acc Machine::dma_read(Core& c, bool shared, uint32_t off, uint32_t* val, uint64_t* cyc,
                      bool* known) {
  (void)shared;
  uint64_t tick = now_tick(c, *cyc);
  if (off == 0x0) {
    int t = dma_alloc_tid();
    if (t < 0) {
      sleep(c, Wait::kDmaAlloc, 0, kStallDmaWait, 0, *cyc);
      return Acc::kSleep;
    }
    if (!c.fc) dma_pending_tid_[c.id].push_back(t);
    *val = static_cast<uint32_t>(t);
    return Acc::kOk;
  }
  if (off == 0x4) {
    uint32_t busy = 0;
    for (int t = 0; t < 16; ++t) {
      if (dma_tid_done_[t] > tick) busy |= 1u << t;
    }
    *val = busy | (dma_allocated_ << 16);
    return Acc::kOk;
  }
  *known = false;
  return Acc::kFault;
}

Acc Machine::dma_write(Core& c, bool shared, uint32_t off, uint32_t val, uint64_t* cyc,
                       bool* known) {
  uint64_t tick = now_tick(c, *cyc);
  if (off == 0x4) {  // free transfer ids, then serve cores blocked on an allocation
    dma_allocated_ &= ~(val & 0xffff);
    for (int i = 0; i < kClusterCores; ++i) {
      Core& w = cores_[i];
      if (w.state != CoreState::kSleeping || w.wait != Wait::kDmaAlloc) continue;
      int t = dma_alloc_tid();
      if (t < 0) break;
      dma_pending_tid_[i].push_back(t);
      wake(w, tick, static_cast<uint32_t>(t));
    }
    return Acc::kOk;
  }
  if (off != 0x0) {
    *known = false;
    return Acc::kFault;
  }
  if (c.fc) {
    fault(c, StopReason::kDeviceError, "the FC cannot program the cluster DMA");
    return Acc::kFault;
  }
  DmaCmd& a = dma_cmd_[c.id][shared ? 1 : 0];
  a.w[a.words++] = val;
  CmdFields f = parse_cmd(a.w[0], plat_->mchan_version);
  int need = f.two_d ? (plat_->mchan_version == 6 ? 4 : 5) : 3;
  if (a.words >= need) {
    dma_issue(c, shared, cyc);
    a.words = 0;
  }
  return stop_ ? Acc::kFault : Acc::kOk;
}

void Machine::dma_issue(Core& c, bool shared, uint64_t* cyc) {
  DmaCmd& a = dma_cmd_[c.id][shared ? 1 : 0];
  CmdFields f = parse_cmd(a.w[0], plat_->mchan_version);
  DmaXfer x{};
  x.core = c.id;
  x.shared = shared;
  x.to_l1 = f.to_l1;
  x.two_d = f.two_d;
  x.event = f.event;
  x.len = f.len;
  x.l1 = a.w[1];
  x.ext = a.w[2];
  x.line = x.len;
  x.stride = x.len;
  if (f.two_d) {
    if (plat_->mchan_version == 6) {
      x.stride = a.w[3] >> 16;
      x.line = a.w[3] & 0xffff;
    } else {
      x.line = a.w[3];
      x.stride = a.w[4];
    }
  }
  std::vector<int>& pend = dma_pending_tid_[c.id];
  if (!pend.empty()) {
    x.tid = pend.front();
    pend.erase(pend.begin());
  } else {
    x.tid = dma_alloc_tid();
    if (x.tid < 0) {
      fault(c, StopReason::kDeviceError, "DMA command pushed with no free transfer id");
      return;
    }
  }
  char what[160];
  std::snprintf(what, sizeof what, "DMA transfer %d (%s, %u bytes, L1 0x%08x, ext 0x%08x%s)", x.tid,
                x.to_l1 ? "L2->L1" : "L1->L2", x.len, x.l1, x.ext, x.two_d ? ", 2D" : "");
  // Validate both sides now, so that a bad transfer names the core that pushed it.
  uint32_t l1off = x.l1 - kL1Base;
  if (x.l1 < kL1Size) l1off = x.l1;  // own-cluster alias
  if (l1off > kL1Size || x.len > kL1Size - l1off) {
    fault(c, StopReason::kDeviceError, std::string(what) + ": L1 side outside L1");
    return;
  }
  if (x.two_d && x.line == 0 && x.len) {
    fault(c, StopReason::kDeviceError, std::string(what) + ": 2D line length 0");
    return;
  }
  uint32_t lines = x.len ? (x.len + x.line - 1) / x.line : 0;
  {
    uint32_t off0;
    Region* r = region_of(x.ext, &off0, nullptr);
    uint64_t last =
        lines ? static_cast<uint64_t>(lines - 1) * x.stride + (x.len - (lines - 1) * x.line) : 0;
    if (x.len && (!r || r == &l1_ || off0 + last > r->size)) {
      fault(c, StopReason::kDeviceError,
            std::string(what) + ": external side outside L2/FC memory");
      return;
    }
  }
  // Queue depth: at most 2 transfers of a core and 8 overall in flight; a full queue stalls.
  uint64_t now = now_tick(c, *cyc);
  for (;;) {
    int mine = 0, all = 0;
    uint64_t first_mine = UINT64_MAX, first_all = UINT64_MAX;
    for (const auto& kv : dma_xfers_) {
      const DmaXfer& o = kv.second;
      if (o.done <= now) continue;
      all++, first_all = std::min(first_all, o.done);
      if (o.core == c.id) mine++, first_mine = std::min(first_mine, o.done);
    }
    uint64_t until = 0;
    if (mine >= kPerCoreQueue)
      until = first_mine;
    else if (all >= kGlobalQueue)
      until = first_all;
    if (!until) break;
    uint64_t stall = cycle_at(c, until) - now / c.period;
    add_stall(c, cyc, stall, kStallDmaWait);
    now = now_tick(c, *cyc);
  }
  double cycles_data =
      x.len / (x.to_l1 ? tm_.dma_in_bpc : tm_.dma_out_bpc) + (x.two_d ? lines * tm_.dma_line : 0.0);
  uint64_t setup = static_cast<uint64_t>(std::llround(tm_.dma_setup * cl_period_));
  uint64_t data = static_cast<uint64_t>(std::llround(cycles_data * cl_period_));
  x.issue = now;
  uint64_t start = std::max(now + setup, dma_engine_free_);
  x.done = start + data;
  dma_engine_free_ = x.done;
  dma_tid_done_[x.tid] = x.done;
  uint32_t serial = dma_serial_++;
  dma_xfers_[serial] = x;
  post(x.done, kEvDmaDone, serial);
  dma_count_++;
  dma_bytes_ += x.len;
  if (trace_) {
    char n[64];
    std::snprintf(n, sizeof n, "%s %u B", x.to_l1 ? "L2->L1" : "L1->L2", x.len);
    trace_segment(20, n, x.issue, x.done,
                  "\"tid\":" + std::to_string(x.tid) + ",\"core\":" + std::to_string(x.core));
  }
}

void Machine::dma_complete(uint32_t idx) {
  auto it = dma_xfers_.find(idx);
  if (it == dma_xfers_.end()) return;
  const DmaXfer x = it->second;
  dma_xfers_.erase(it);
  uint32_t l1off = x.l1 < kL1Size ? x.l1 : x.l1 - kL1Base;
  uint32_t eoff;
  Region* r = region_of(x.ext, &eoff, nullptr);
  uint32_t done = 0, line = 0;
  while (done < x.len && r) {
    uint32_t n = std::min(x.line, x.len - done);
    uint32_t e = eoff + line * x.stride;
    if (x.to_l1) {
      std::memcpy(l1_.mem.data() + l1off + done, r->mem.data() + e, n);
      l1_.invalidate(l1off + done, n);
    } else {
      std::memcpy(r->mem.data() + e, l1_.mem.data() + l1off + done, n);
      r->invalidate(e, n);
    }
    done += n;
    line++;
  }
  if (x.event) {
    if (x.shared)
      eu_raise(0xff, 1u << 22, x.done);
    else
      eu_raise(1u << x.core, 1u << 8, x.done);
  }
}

}  // namespace gap8emu
