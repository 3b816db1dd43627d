// The cluster's L1 TCDM: 64 KB in 16 word-interleaved banks (bank = (addr >> 2) & 15). The
// cluster cores reach it through the banks, one access per bank and cycle; the FC crosses
// into the cluster (Timing::fc_l1). View 1 of the device is the test-and-set alias (a load
// returns the word and sets it to all ones).
#ifndef GAP8EMU_L1_TCDM_H
#define GAP8EMU_L1_TCDM_H

#include "memory.h"

namespace gap8emu {

constexpr uint32_t kL1Banks = 16;
constexpr uint32_t kL1ViewTestAndSet = 1;

class L1Tcdm : public Memory {
 public:
  explicit L1Tcdm(const DeviceEnv& env);
  static unsigned bank_of(uint32_t addr) { return (addr >> 2) & (kL1Banks - 1); }
  // Claims bank b for an access wanted at cycle t; returns the cycles the access waits.
  // Accesses are simulated in time order (equal times in core index order, the arbitration
  // order), so a request waits for every earlier one on its bank: k cores on one bank in
  // one cycle are served over k cycles (GAP8.md: the losers retry next cycle).
  uint64_t bank_wait(unsigned b, uint64_t t) {
    const uint64_t w = bank_free_[b] > t ? bank_free_[b] - t : 0;
    bank_free_[b] = t + w + 1;
    return w;
  }

 private:
  uint64_t bank_free_[kL1Banks] = {};  // first cycle each bank is free again
};

}  // namespace gap8emu

#endif  // GAP8EMU_L1_TCDM_H
