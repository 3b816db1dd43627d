// The uDMA (SoC peripheral DMA) with the HyperBus channels (peripheral 3) to the 8 MB
// HyperRAM (L3): RX (L3 -> L2) and TX (L2 -> L3). One bus serves the transfers in order: a
// fixed set-up, then the bytes at the configured HyperBus bandwidth. A channel holds one
// transfer in progress and one queued. The other words of the uDMA are kept (stubs).
#ifndef GAP8EMU_UDMA_H
#define GAP8EMU_UDMA_H

#include <map>

#include "region.h"
#include "stub_regs.h"

namespace gap8emu {

constexpr uint32_t kL3Size = 8 * 1024 * 1024;

class Udma : public Device {
 public:
  using Device::Device;
  // Loads the HyperRAM image (--l3 or EmuConfig::l3_data).
  bool open(std::string* err) override;
  void add_stats(RunStats* s) const override { s->udma_transfers = count_, s->udma_bytes = bytes_; }
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;
  void complete(uint32_t serial) override;

 private:
  int live(int ch, uint64_t now) const;

  ZeroBuf<uint8_t> l3_;
  uint32_t regs_[64] = {};  // the HyperBus channel registers
  StubWords other_;
  struct Xfer {
    int ch;  // 0 RX (L3 -> L2), 1 TX
    uint32_t l2, l3, size;
    uint64_t done;
    bool cancelled;
  };
  std::map<uint32_t, Xfer> xfers_;  // queued or in flight, by serial number
  uint32_t serial_ = 0;
  uint64_t bus_free_ = 0;
  uint64_t count_ = 0, bytes_ = 0;
};

}  // namespace gap8emu

#endif  // GAP8EMU_UDMA_H
