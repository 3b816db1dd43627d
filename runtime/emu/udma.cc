#include "udma.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "address_map.h"

namespace gap8emu {
namespace {

constexpr uint32_t kRegBase = kReg_UDMA_HYPER_RX_ADDR;  // the channel registers' block
constexpr uint32_t kRegEnd = kRegBase + 0x100;
constexpr uint32_t kRxCfg = kReg_UDMA_HYPER_RX_CFG, kTxCfg = kReg_UDMA_HYPER_TX_CFG;
constexpr uint32_t kCfgEn = 0x10, kCfgClear = 0x20;
constexpr uint32_t kHyperFlash = 0x01000000;  // the chip-select bit of the external address

}  // namespace

bool Udma::open(std::string* err) {
  const EmuConfig& cfg = *env_.cfg;
  l3_.reset(kL3Size);
  if (!cfg.l3_file.empty()) {
    std::vector<uint8_t> img;
    if (!read_input_file(cfg.l3_file, kL3Size, &img, err)) {
      *err += " (--l3: the HyperRAM holds 8 MB)";
      return false;
    }
    std::copy(img.begin(), img.end(), l3_.data());
  } else if (!cfg.l3_data.empty()) {
    if (cfg.l3_data.size() > kL3Size) {
      *err = "L3 image larger than the 8 MB HyperRAM";
      return false;
    }
    std::copy(cfg.l3_data.begin(), cfg.l3_data.end(), l3_.data());
  }
  return true;
}

// Transfers of channel ch queued or in flight at tick now.
int Udma::live(int ch, uint64_t now) const {
  int n = 0;
  for (const auto& kv : xfers_) {
    if (kv.second.ch == ch && !kv.second.cancelled && kv.second.done > now) n++;
  }
  return n;
}

Acc Udma::read(Access& a, uint32_t, uint32_t off, uint32_t* val) {
  if (off < kRegBase || off >= kRegEnd) return *val = other_.get(off), Acc::kOk;
  uint32_t r = (off - kRegBase) / 4;
  if (off == kRxCfg || off == kTxCfg) {
    const int n = live(off == kRxCfg ? 0 : 1, a.start_tick());
    *val = (regs_[r] & ~(kCfgEn | kCfgClear)) | (n >= 1 ? kCfgEn : 0) | (n >= 2 ? kCfgClear : 0);
    return Acc::kOk;
  }
  *val = regs_[r];
  return Acc::kOk;
}

Acc Udma::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  if (off < kRegBase || off >= kRegEnd) return other_.set(off, val), Acc::kOk;
  Core& c = a.core;
  regs_[(off - kRegBase) / 4] = val;
  if (off != kRxCfg && off != kTxCfg) return Acc::kOk;
  int ch = off == kRxCfg ? 0 : 1;
  uint64_t now = a.start_tick();
  if (val & kCfgClear) {  // clear: drop what is queued or in flight on this channel
    for (auto& kv : xfers_) {
      if (kv.second.ch == ch) kv.second.cancelled = true;
    }
  }
  if (!(val & kCfgEn)) return Acc::kOk;
  Xfer x{};
  x.ch = ch;
  x.l2 = regs_[(off - 8 - kRegBase) / 4];
  x.size = regs_[(off - 4 - kRegBase) / 4];
  x.l3 = regs_[(kReg_UDMA_HYPER_EXT_ADDR - kRegBase) / 4];
  char what[128];
  std::snprintf(what, sizeof what, "uDMA %s transfer (%u bytes, L2 0x%08x, L3 0x%08x)",
                ch == 0 ? "RX" : "TX", x.size, x.l2, x.l3);
  if (x.l3 & kHyperFlash) {
    host_.fault(c, StopReason::kDeviceError, std::string(what) + ": HyperFlash is not modelled");
    return Acc::kFault;
  }
  if (x.l3 > kL3Size || x.size > kL3Size - x.l3) {
    host_.fault(c, StopReason::kDeviceError, std::string(what) + ": outside the 8 MB HyperRAM");
    return Acc::kFault;
  }
  uint32_t o;
  Region* reg = host_.ext_memory(x.l2, &o);
  if (x.size && (!reg || x.size > reg->size - o)) {
    host_.fault(c, StopReason::kDeviceError, std::string(what) + ": L2 side outside L2/FC memory");
    return Acc::kFault;
  }
  if (live(ch, now) >= 2) {
    host_.fault(
        c, StopReason::kDeviceError,
        std::string(what) + ": channel already holds two transfers (poll bit 5 of the config)");
    return Acc::kFault;
  }
  const Timing& tm = *env_.tm;
  const double ticks_per_byte =
      static_cast<double>(env_.clocks.ticks_per_sec) / (env_.cfg->hyper_mbps * 1e6);
  uint64_t start = std::max(now, bus_free_);
  uint64_t dur = tm.udma_setup * env_.clocks.fc_period +
                 static_cast<uint64_t>(std::llround((tm.udma_cmd_bytes + x.size) * ticks_per_byte));
  x.done = start + dur;
  bus_free_ = x.done;
  xfers_[serial_] = x;
  host_.post(x.done, this, serial_++);
  count_++, bytes_ += x.size;
  if (host_.tracing()) {
    char nm[64];
    std::snprintf(nm, sizeof nm, "%s %u B", ch == 0 ? "L3->L2" : "L2->L3", x.size);
    host_.trace(21, nm, start, x.done, "");
  }
  return Acc::kOk;
}

void Udma::complete(uint32_t idx) {
  auto it = xfers_.find(idx);
  if (it == xfers_.end()) return;
  Xfer x = it->second;
  xfers_.erase(it);
  if (x.cancelled) return;
  uint32_t o;
  Region* reg = host_.ext_memory(x.l2, &o);
  if (reg && x.size && x.ch == 0) {
    std::memcpy(reg->mem.data() + o, l3_.data() + x.l3, x.size);
    reg->invalidate(o, x.size);
  } else if (reg && x.size) {
    std::memcpy(l3_.data() + x.l3, reg->mem.data() + o, x.size);
  }
  host_.raise_fc(x.ch == 0 ? kFcEvUdmaRx : kFcEvUdmaTx, x.done);
}

std::unique_ptr<Device> make_udma(const DeviceEnv& env) {
  return std::make_unique<Udma>(env);
}

}  // namespace gap8emu
