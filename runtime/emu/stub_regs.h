// Plain read/write words: the registers of blocks whose effect is not modelled (I-cache
// control, FLL, GPIO, ...) and the unmodelled registers of the other devices. A word reads
// what was last written to it, 0 before.
#ifndef GAP8EMU_STUB_REGS_H
#define GAP8EMU_STUB_REGS_H

#include <cstdint>
#include <map>

#include "device.h"

namespace gap8emu {

class StubWords {
 public:
  uint32_t get(uint32_t off) const {
    auto it = words_.find(off);
    return it == words_.end() ? 0 : it->second;
  }
  void set(uint32_t off, uint32_t v) { words_[off] = v; }

 private:
  std::map<uint32_t, uint32_t> words_;
};

class StubRegs : public Device {
 public:
  using Device::Device;
  Acc read(Access&, uint32_t, uint32_t off, uint32_t* val) override {
    return *val = words_.get(off), Acc::kOk;
  }
  Acc write(Access&, uint32_t, uint32_t off, uint32_t val) override {
    return words_.set(off, val), Acc::kOk;
  }

 private:
  StubWords words_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_STUB_REGS_H
