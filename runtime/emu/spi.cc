// SPI master 0 (uDMA +0x080), TX channel: the bytes the application sends to the drone's
// MCU. Registers: +0x10 TX L2 address, +0x14 TX size, +0x18 TX config (write bit 4 queues
// a send, bit 5 drops what is queued; read bit 4 = a send is queued or running, bit 5 = a
// second one is queued). The RX channel (+0x00..) keeps its words; receiving is not
// modelled. GAP8's SPIM takes command words (chip select, mode, lengths) in the TX stream;
// this model has no command decoder: every TX byte is payload, sent at --spi-mhz, one bit
// per clock, one send after the other.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "machine.h"

namespace gap8emu {
namespace {

constexpr uint32_t kTxAddr = 0x10, kTxSize = 0x14, kTxCfg = 0x18, kRxCfg = 0x08;
constexpr uint32_t kCfgEn = 1u << 4, kCfgClear = 1u << 5;

}  // namespace

Acc Machine::spi_access(Core& c, uint32_t off, bool write, uint32_t* val) {
  const uint32_t r = (off & 0x7f) / 4;
  if (!write) {
    *val = spi_.regs[r];
    if (off == kTxCfg) {
      const size_t n = spi_.sends.size();
      *val = (*val & ~(kCfgEn | kCfgClear)) | (n >= 1 ? kCfgEn : 0) | (n >= 2 ? kCfgClear : 0);
    }
    return Acc::kOk;
  }
  spi_.regs[r] = *val;
  if (off == kRxCfg && (*val & kCfgEn)) {
    fault(c, StopReason::kDeviceError, "SPI receive (SPIM0 RX channel) is not modelled");
    return Acc::kFault;
  }
  if (off != kTxCfg) return Acc::kOk;
  if (*val & kCfgClear) spi_.sends.clear();  // what was not sent is dropped
  if (!(*val & kCfgEn)) return Acc::kOk;
  SpiState::Send s{};
  s.l2 = spi_.regs[kTxAddr / 4];
  s.size = spi_.regs[kTxSize / 4];
  char what[128];
  std::snprintf(what, sizeof what, "SPI send (%u bytes from 0x%08x)", s.size, s.l2);
  uint32_t o;
  Region* reg = ext_memory(s.l2, &o);
  if (s.size && (!reg || s.size > reg->size - o)) {
    fault(c, StopReason::kDeviceError, std::string(what) + ": outside L2/FC memory");
    return Acc::kFault;
  }
  if (spi_.sends.size() >= 2) {
    fault(c, StopReason::kDeviceError,
          std::string(what) + ": the channel already holds two sends (poll bit 5 of the config)");
    return Acc::kFault;
  }
  const uint64_t now = c.cycle * c.period;
  s.queued = now;
  s.start = std::max(now, spi_.free_tick);
  s.done = s.start + static_cast<uint64_t>(std::llround(double(s.size) * spi_.ticks_per_byte));
  spi_.free_tick = s.done;
  s.serial = spi_.serial++;
  spi_.sends.push_back(s);
  post(s.done, nullptr, s.serial | kLegacySpi);
  return Acc::kOk;
}

void Machine::spi_complete(uint32_t serial) {
  auto it = std::find_if(spi_.sends.begin(), spi_.sends.end(),
                         [&](const SpiState::Send& s) { return s.serial == serial; });
  if (it == spi_.sends.end()) return;  // dropped by a clear
  const SpiState::Send s = *it;
  spi_.sends.erase(it);
  uint32_t o;
  Region* reg = ext_memory(s.l2, &o);
  if (s.size && !reg) return;
  if (spi_.out && s.size) {
    std::fwrite(reg->mem.data() + o, 1, s.size, spi_.out.get());
    std::fflush(spi_.out.get());  // readers follow the run (autotiler progress)
  }
  if (dev_log_) {
    std::fprintf(dev_log_.get(), "spi %llu bytes %u queued %llu start %llu done %llu\n",
                 static_cast<unsigned long long>(spi_.completed), s.size,
                 static_cast<unsigned long long>(s.queued / clk_.fc_period),
                 static_cast<unsigned long long>(s.start / clk_.fc_period),
                 static_cast<unsigned long long>(s.done / clk_.fc_period));
  }
  spi_.completed++;
  spi_.bytes += s.size;
  if (trace_) {
    char nm[64];
    std::snprintf(nm, sizeof nm, "SPI %u B", s.size);
    trace(23, nm, s.start, s.done, "");
  }
}

}  // namespace gap8emu
