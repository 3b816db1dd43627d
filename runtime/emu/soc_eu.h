// The SoC event unit (row SOC_EU): +0x00 SW_EVENT, a write raises a software event on the
// FC (FcEvent::kFcEvSoftware, which wakes an FC asleep in `wfi`); the cluster's runtime
// writes it when a cluster call is done. The other registers (the event masks of the FC
// and the cluster) are plain words: the FC's `wfi` wakes on any FC event.
#ifndef GAP8EMU_SOC_EU_H
#define GAP8EMU_SOC_EU_H

#include "device.h"
#include "stub_regs.h"

namespace gap8emu {

class SocEu : public Device {
 public:
  using Device::Device;
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  StubWords other_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_SOC_EU_H
