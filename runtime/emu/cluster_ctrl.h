// Cluster control: the boot address of each cluster core (+0x40 + 4 * core) and fetch
// enable (+0x08: a bit set starts that core at its boot address). Other words are kept.
#ifndef GAP8EMU_CLUSTER_CTRL_H
#define GAP8EMU_CLUSTER_CTRL_H

#include "stub_regs.h"

namespace gap8emu {

class ClusterCtrl : public Device {
 public:
  using Device::Device;
  uint32_t boot_addr(int core) const { return boot_addr_[core]; }
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;

 private:
  uint32_t boot_addr_[kClusterCores] = {};
  uint32_t fetch_en_ = 0;
  StubWords other_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_CLUSTER_CTRL_H
