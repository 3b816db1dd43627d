// SPI master 0 (uDMA +0x080), TX channel: the bytes the application sends to the drone's
// MCU. Registers: +0x10 TX L2 address, +0x14 TX size, +0x18 TX config (write bit 4 queues
// a send, bit 5 drops what is queued; read bit 4 = a send is queued or running, bit 5 = a
// second one is queued). The RX channel (+0x00..) keeps its words; receiving is not
// modelled. GAP8's SPIM takes command words (chip select, mode, lengths) in the TX stream;
// this model has no command decoder: every TX byte is payload, sent at --spi-mhz, one bit
// per clock, one send after the other.
#include "spi.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "region.h"

namespace gap8emu {
namespace {

constexpr uint32_t kTxAddr = 0x10, kTxSize = 0x14, kTxCfg = 0x18, kRxCfg = 0x08;
constexpr uint32_t kCfgEn = 1u << 4, kCfgClear = 1u << 5;

}  // namespace

bool Spi::configure(std::string* err) {
  const EmuConfig& cfg = *env_.cfg;
  if (!(cfg.spi_mhz >= 0.001 && cfg.spi_mhz <= 100.0)) {
    *err = "--spi-mhz must be between 0.001 and 100";
    return false;
  }
  ticks_per_byte_ = 8.0 * double(env_.clocks.ticks_per_sec) / (cfg.spi_mhz * 1e6);
  return true;
}

bool Spi::open(std::string* err) {
  const EmuConfig& cfg = *env_.cfg;
  return cfg.spi_out_file.empty() || open_output_file(cfg.spi_out_file, "--spi-out", &out_, err);
}

Acc Spi::read(Access&, uint32_t, uint32_t off, uint32_t* val) {
  *val = regs_[(off & 0x7f) / 4];
  if (off == kTxCfg) {
    const size_t n = sends_.size();
    *val = (*val & ~(kCfgEn | kCfgClear)) | (n >= 1 ? kCfgEn : 0) | (n >= 2 ? kCfgClear : 0);
  }
  return Acc::kOk;
}

Acc Spi::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  regs_[(off & 0x7f) / 4] = val;
  if (off == kRxCfg && (val & kCfgEn)) {
    host_.fault(a.core, StopReason::kDeviceError, "SPI receive (SPIM0 RX channel) is not modelled");
    return Acc::kFault;
  }
  if (off != kTxCfg) return Acc::kOk;
  if (val & kCfgClear) sends_.clear();  // what was not sent is dropped
  if (!(val & kCfgEn)) return Acc::kOk;
  return queue_send(a);
}

Acc Spi::queue_send(Access& a) {
  Send s{};
  s.l2 = regs_[kTxAddr / 4];
  s.size = regs_[kTxSize / 4];
  char what[128];
  std::snprintf(what, sizeof what, "SPI send (%u bytes from 0x%08x)", s.size, s.l2);
  uint32_t o;
  Region* reg = host_.ext_memory(s.l2, &o);
  if (s.size && (!reg || s.size > reg->size - o)) {
    host_.fault(a.core, StopReason::kDeviceError, std::string(what) + ": outside L2/FC memory");
    return Acc::kFault;
  }
  if (sends_.size() >= 2) {
    host_.fault(
        a.core, StopReason::kDeviceError,
        std::string(what) + ": the channel already holds two sends (poll bit 5 of the config)");
    return Acc::kFault;
  }
  const uint64_t now = a.start_tick();
  s.queued = now;
  s.start = std::max(now, free_tick_);
  s.done = s.start + static_cast<uint64_t>(std::llround(double(s.size) * ticks_per_byte_));
  free_tick_ = s.done;
  s.serial = serial_++;
  host_.post(s.done, this, s.serial);
  sends_.push_back(s);
  return Acc::kOk;
}

void Spi::complete(uint32_t serial) {
  auto it =
      std::find_if(sends_.begin(), sends_.end(), [&](const Send& s) { return s.serial == serial; });
  if (it == sends_.end()) return;  // dropped by a clear
  const Send s = *it;
  sends_.erase(it);
  uint32_t o;
  Region* reg = host_.ext_memory(s.l2, &o);
  if (s.size && !reg) return;
  if (out_ && s.size) {
    std::fwrite(reg->mem.data() + o, 1, s.size, out_.get());
    std::fflush(out_.get());  // readers follow the run (autotiler progress)
  }
  if (host_.tracing()) {
    char nm[64];
    std::snprintf(nm, sizeof nm, "SPI %u B", s.size);
    host_.trace(23, nm, s.start, s.done, "");
  }
  const uint64_t fc = env_.clocks.fc_period;
  if (FILE* log = host_.device_log()) {
    std::fprintf(log, "spi %llu bytes %u queued %llu start %llu done %llu\n",
                 static_cast<unsigned long long>(sent_), s.size,
                 static_cast<unsigned long long>(s.queued / fc),
                 static_cast<unsigned long long>(s.start / fc),
                 static_cast<unsigned long long>(s.done / fc));
  }
  sent_++;
  host_.raise_fc(kFcEvSpi, s.done);
}

std::unique_ptr<Device> make_spi(const DeviceEnv& env) {
  return std::make_unique<Spi>(env);
}

}  // namespace gap8emu
