// The uDMA HyperBus channels (GAP8 peripheral 3): RX (L3 -> L2) and TX (L2 -> L3) to the
// 8 MB HyperRAM. One bus serves the transfers in order: a fixed set-up, then the bytes at
// the configured HyperBus bandwidth. A channel holds one transfer in progress and one queued.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "machine.h"

namespace gap8emu {
namespace {

constexpr uint32_t kRegBase = 0x180;  // offsets inside the uDMA (0x1A102000)
constexpr uint32_t kRegEnd = 0x280;
constexpr uint32_t kExtAddr = 0x1A0;

}  // namespace

Acc Machine::udma_read(Core& c, uint32_t off, uint32_t* val, bool* known) {
  *known = true;
  if (off < kRegBase || off >= kRegEnd) return *val = stub_regs_[0x1A102000 + off], Acc::kOk;
  uint32_t r = (off - kRegBase) / 4;
  if (off == 0x188 || off == 0x198) {
    int ch = off == 0x188 ? 0 : 1;
    uint64_t now = c.cycle * c.period;
    int n = 0;
    for (const auto& kv : udma_xfers_) {
      if (kv.second.ch == ch && !kv.second.cancelled && kv.second.done > now) n++;
    }
    *val = (udma_regs_[r] & ~0x30u) | (n >= 1 ? 0x10u : 0) | (n >= 2 ? 0x20u : 0);
    return Acc::kOk;
  }
  *val = udma_regs_[r];
  return Acc::kOk;
}

Acc Machine::udma_write(Core& c, uint32_t off, uint32_t val, bool* known) {
  *known = true;
  if (off < kRegBase || off >= kRegEnd) return stub_regs_[0x1A102000 + off] = val, Acc::kOk;
  uint32_t r = (off - kRegBase) / 4;
  udma_regs_[r] = val;
  if (off != 0x188 && off != 0x198) return Acc::kOk;
  int ch = off == 0x188 ? 0 : 1;
  uint64_t now = c.cycle * c.period;
  if (val & 0x20) {  // clear: drop what is queued or in flight on this channel
    for (auto& kv : udma_xfers_) {
      if (kv.second.ch == ch) kv.second.cancelled = true;
    }
  }
  if (!(val & 0x10)) return Acc::kOk;
  UdmaXfer x{};
  x.ch = ch;
  x.l2 = udma_regs_[(off - 8 - kRegBase) / 4];
  x.size = udma_regs_[(off - 4 - kRegBase) / 4];
  x.l3 = udma_regs_[(kExtAddr - kRegBase) / 4];
  char what[128];
  std::snprintf(what, sizeof what, "uDMA %s transfer (%u bytes, L2 0x%08x, L3 0x%08x)",
                ch == 0 ? "RX" : "TX", x.size, x.l2, x.l3);
  if (x.l3 & 0x01000000) {
    fault(c, StopReason::kDeviceError, std::string(what) + ": HyperFlash is not modelled");
    return Acc::kFault;
  }
  if (x.l3 > kL3Size || x.size > kL3Size - x.l3) {
    fault(c, StopReason::kDeviceError, std::string(what) + ": outside the 8 MB HyperRAM");
    return Acc::kFault;
  }
  uint32_t o;
  Region* reg = region_of(x.l2, &o, nullptr);
  if (x.size && (!reg || reg == &l1_ || x.size > reg->size - o)) {
    fault(c, StopReason::kDeviceError, std::string(what) + ": L2 side outside L2/FC memory");
    return Acc::kFault;
  }
  int n = 0;
  for (const auto& kv : udma_xfers_) {
    if (kv.second.ch == ch && !kv.second.cancelled && kv.second.done > now) n++;
  }
  if (n >= 2) {
    fault(c, StopReason::kDeviceError,
          std::string(what) + ": channel already holds two transfers (poll bit 5 of the config)");
    return Acc::kFault;
  }
  uint64_t start = std::max(now, udma_bus_free_);
  uint64_t dur =
      tm_.udma_setup * fc_period_ +
      static_cast<uint64_t>(std::llround((tm_.udma_cmd_bytes + x.size) * udma_ticks_per_byte_));
  x.done = start + dur;
  udma_bus_free_ = x.done;
  uint32_t serial = udma_serial_++;
  udma_xfers_[serial] = x;
  post(x.done, kEvUdmaDone, serial);
  udma_count_++;
  udma_bytes_ += x.size;
  if (trace_) {
    char nm[64];
    std::snprintf(nm, sizeof nm, "%s %u B", ch == 0 ? "L3->L2" : "L2->L3", x.size);
    trace_segment(21, nm, start, x.done, "");
  }
  return Acc::kOk;
}

void Machine::udma_complete(uint32_t idx) {
  auto it = udma_xfers_.find(idx);
  if (it == udma_xfers_.end()) return;
  UdmaXfer x = it->second;
  udma_xfers_.erase(it);
  if (x.cancelled || !x.size) return;
  uint32_t o;
  Region* reg = region_of(x.l2, &o, nullptr);
  if (!reg) return;
  if (x.ch == 0) {
    std::memcpy(reg->mem.data() + o, l3_.data() + x.l3, x.size);
    reg->invalidate(o, x.size);
  } else {
    std::memcpy(l3_.data() + x.l3, reg->mem.data() + o, x.size);
  }
}

}  // namespace gap8emu
