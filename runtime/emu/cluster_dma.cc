#include "cluster_dma.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "address_map.h"
#include "platform.h"
#include "region.h"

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

int ClusterDma::alloc_tid() {
  for (int t = 0; t < 16; ++t) {
    if (!((allocated_ >> t) & 1)) {
      allocated_ |= 1u << t;
      return t;
    }
  }
  return -1;
}

Acc ClusterDma::read(Access& a, uint32_t, uint32_t off, uint32_t* val) {
  Core& c = a.core;
  uint64_t tick = a.tick();
  if (off == kReg_DMA_DEMUX_CMD) {
    int t = alloc_tid();
    if (t < 0) {
      host_.sleep(c, Wait::kDmaAlloc, kStallDmaWait, 0, *a.cyc);
      return Acc::kSleep;
    }
    if (!c.fc) pending_tid_[c.id].push_back(t);
    *val = static_cast<uint32_t>(t);
    return Acc::kOk;
  }
  if (off == kReg_DMA_DEMUX_STATUS) {
    uint32_t busy = 0;
    for (int t = 0; t < 16; ++t) {
      if (tid_done_[t] > tick) busy |= 1u << t;
    }
    *val = busy | (allocated_ << 16);
    return Acc::kOk;
  }
  return Acc::kNoReg;
}

Acc ClusterDma::write(Access& a, uint32_t view, uint32_t off, uint32_t val) {
  Core& c = a.core;
  const bool shared = view == kDmaViewShared;
  uint64_t tick = a.tick();
  if (off ==
      kReg_DMA_DEMUX_STATUS) {  // free transfer ids, then serve cores blocked on an allocation
    allocated_ &= ~(val & 0xffff);
    for (int i = 0; i < kClusterCores; ++i) {
      Core& w = host_.core(i);
      if (w.state != CoreState::kSleeping || w.wait != Wait::kDmaAlloc) continue;
      int t = alloc_tid();
      if (t < 0) break;
      pending_tid_[i].push_back(t);
      host_.wake(w, tick, static_cast<uint32_t>(t));
    }
    return Acc::kOk;
  }
  if (off != kReg_DMA_DEMUX_CMD) return Acc::kNoReg;
  if (c.fc) {
    host_.fault(c, StopReason::kDeviceError, "the FC cannot program the cluster DMA");
    return Acc::kFault;
  }
  Cmd& k = cmd_[c.id][shared ? 1 : 0];
  k.w[k.words++] = val;
  CmdFields f = parse_cmd(k.w[0], env_.plat->mchan_version);
  int need = f.two_d ? (env_.plat->mchan_version == 6 ? 4 : 5) : 3;
  if (k.words >= need) {
    issue(a, shared);
    k.words = 0;
  }
  return host_.stopped() ? Acc::kFault : Acc::kOk;
}

void ClusterDma::issue(Access& ac, bool shared) {
  Core& c = ac.core;
  const Cmd& a = cmd_[c.id][shared ? 1 : 0];
  const uint32_t version = static_cast<uint32_t>(env_.plat->mchan_version);
  CmdFields f = parse_cmd(a.w[0], static_cast<int>(version));
  Xfer x{};
  x.core = c.id, x.shared = shared;
  x.to_l1 = f.to_l1, x.two_d = f.two_d, x.event = f.event;
  x.len = x.line = x.stride = f.len;  // 1D: one line
  x.l1 = a.w[1], x.ext = a.w[2];
  if (f.two_d) {
    if (version == 6) {
      x.stride = a.w[3] >> 16;
      x.line = a.w[3] & 0xffff;
    } else {
      x.line = a.w[3];
      x.stride = a.w[4];
    }
  }
  std::vector<int>& pend = pending_tid_[c.id];
  if (!pend.empty()) {
    x.tid = pend.front();
    pend.erase(pend.begin());
  } else {
    x.tid = alloc_tid();
    if (x.tid < 0) {
      host_.fault(c, StopReason::kDeviceError, "DMA command pushed with no free transfer id");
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
    host_.fault(c, StopReason::kDeviceError, std::string(what) + ": L1 side outside L1");
    return;
  }
  if (x.two_d && x.line == 0 && x.len) {
    host_.fault(c, StopReason::kDeviceError, std::string(what) + ": 2D line length 0");
    return;
  }
  uint32_t lines = x.len ? (x.len + x.line - 1) / x.line : 0;
  {
    uint32_t off0;
    Region* r = host_.ext_memory(x.ext, &off0);
    uint64_t last =
        lines ? static_cast<uint64_t>(lines - 1) * x.stride + (x.len - (lines - 1) * x.line) : 0;
    if (x.len && (!r || off0 + last > r->size)) {
      host_.fault(c, StopReason::kDeviceError,
                  std::string(what) + ": external side outside L2/FC memory");
      return;
    }
  }
  // Queue depth: at most 2 transfers of a core and 8 overall in flight; a full queue stalls.
  uint64_t now = ac.tick();
  for (;;) {
    int mine = 0, all = 0;
    uint64_t first_mine = UINT64_MAX, first_all = UINT64_MAX;
    for (const auto& kv : xfers_) {
      const Xfer& o = kv.second;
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
    uint64_t stall = (until + c.period - 1) / c.period - now / c.period;
    ac.stall(stall, kStallDmaWait);
    now = ac.tick();
  }
  double cycles_data = x.len / (x.to_l1 ? env_.tm->dma_in_bpc : env_.tm->dma_out_bpc) +
                       (x.two_d ? lines * env_.tm->dma_line : 0.0);
  uint64_t setup = static_cast<uint64_t>(std::llround(env_.tm->dma_setup * env_.clocks.cl_period));
  uint64_t data = static_cast<uint64_t>(std::llround(cycles_data * env_.clocks.cl_period));
  x.issue = now;
  uint64_t start = std::max(now + setup, engine_free_);
  x.done = start + data;
  engine_free_ = x.done;
  tid_done_[x.tid] = x.done;
  uint32_t serial = serial_++;
  xfers_[serial] = x;
  host_.post(x.done, this, serial);
  count_++;
  bytes_ += x.len;
  if (host_.tracing()) {
    char n[64];
    std::snprintf(n, sizeof n, "%s %u B", x.to_l1 ? "L2->L1" : "L1->L2", x.len);
    host_.trace(20, n, x.issue, x.done,
                "\"tid\":" + std::to_string(x.tid) + ",\"core\":" + std::to_string(x.core));
  }
}

void ClusterDma::complete(uint32_t idx) {
  auto it = xfers_.find(idx);
  if (it == xfers_.end()) return;
  const Xfer x = it->second;
  xfers_.erase(it);
  Region& l1 = *host_.tcdm();
  uint32_t l1off = x.l1 < kL1Size ? x.l1 : x.l1 - kL1Base;
  uint32_t eoff;
  Region* r = host_.ext_memory(x.ext, &eoff);
  uint32_t done = 0, line = 0;
  while (done < x.len && r) {
    uint32_t n = std::min(x.line, x.len - done);
    uint32_t e = eoff + line * x.stride;
    if (x.to_l1) {
      std::memcpy(l1.mem.data() + l1off + done, r->mem.data() + e, n);
      l1.invalidate(l1off + done, n);
    } else {
      std::memcpy(r->mem.data() + e, l1.mem.data() + l1off + done, n);
      r->invalidate(e, n);
    }
    done += n;
    line++;
  }
  if (x.event) {
    if (x.shared)
      host_.raise(0xff, 1u << 22, x.done);
    else
      host_.raise(1u << x.core, 1u << 8, x.done);
  }
}

std::unique_ptr<Device> make_cluster_dma(const DeviceEnv& env) {
  return std::make_unique<ClusterDma>(env);
}

}  // namespace gap8emu
