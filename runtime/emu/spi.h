// The SPI master 0 of GAP8 (uDMA peripheral 1) as the DroNet application uses it: the TX
// channel sends bytes from L2 to the drone's MCU at the SPI clock; the emulator records
// them (--spi-out). Register semantics and timing are in docs/app.md ("Emulated devices")
// and spi.cc.
#ifndef GAP8EMU_SPI_H
#define GAP8EMU_SPI_H

#include <cstdint>
#include <vector>

#include "device.h"

namespace gap8emu {

class Spi : public Device {
 public:
  using Device::Device;
  // --spi-mhz, then the --spi-out file.
  bool configure(std::string* err) override;
  bool open(std::string* err) override;
  void complete(uint32_t serial) override;
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  Acc queue_send(Access& a);

  double ticks_per_byte_ = 0;
  uint32_t regs_[0x20] = {};
  uint64_t free_tick_ = 0;
  struct Send {
    uint32_t l2, size;
    uint64_t queued, start, done;
    uint32_t serial;
  };
  std::vector<Send> sends_;  // queued or in flight, oldest first (at most 2)
  uint32_t serial_ = 0;
  uint64_t sent_ = 0;  // sends completed
  File out_;           // --spi-out: every byte sent, in order
};

}  // namespace gap8emu

#endif  // GAP8EMU_SPI_H
