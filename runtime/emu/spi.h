// The SPI master 0 of GAP8 (uDMA peripheral 1) as the DroNet application uses it: the TX
// channel sends bytes from L2 to the drone's MCU at the SPI clock; the emulator records
// them (--spi-out). Register semantics and timing are in docs/app.md ("Emulated devices");
// the Machine methods that drive it are in spi.cc.
#ifndef GAP8EMU_SPI_H
#define GAP8EMU_SPI_H

#include <cstdint>
#include <vector>

#include "camera.h"

namespace gap8emu {

constexpr uint32_t kSpimBase = 1 * 0x80;  // offset in the uDMA: RX +0x00, TX +0x10

struct SpiState {
  double ticks_per_byte = 0;
  uint32_t regs[0x20] = {};
  uint64_t free_tick = 0;
  struct Send {
    uint32_t l2, size;
    uint64_t queued, start, done;
    uint32_t serial;
  };
  std::vector<Send> sends;  // queued or in flight, oldest first (at most 2)
  uint32_t serial = 0;
  uint64_t completed = 0, bytes = 0;
  File out;  // --spi-out: every byte sent, in order
};

}  // namespace gap8emu

#endif  // GAP8EMU_SPI_H
