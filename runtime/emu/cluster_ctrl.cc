#include "cluster_ctrl.h"

#include "address_map.h"

namespace gap8emu {
namespace {

constexpr uint32_t kBootEnd = kReg_CL_CTRL_BOOT_ADDR0 + 4 * kClusterCores;

}  // namespace

Acc ClusterCtrl::read(Access&, uint32_t, uint32_t off, uint32_t* val) {
  if (off == kReg_CL_CTRL_FETCH_ENABLE)
    *val = fetch_en_;
  else if (off >= kReg_CL_CTRL_BOOT_ADDR0 && off < kBootEnd)
    *val = boot_addr_[(off - kReg_CL_CTRL_BOOT_ADDR0) / 4];
  else
    *val = other_.get(off);
  return Acc::kOk;
}

Acc ClusterCtrl::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  if (off >= kReg_CL_CTRL_BOOT_ADDR0 && off < kBootEnd) {
    boot_addr_[(off - kReg_CL_CTRL_BOOT_ADDR0) / 4] = val;
    return Acc::kOk;
  }
  if (off != kReg_CL_CTRL_FETCH_ENABLE) return other_.set(off, val), Acc::kOk;
  fetch_en_ = val;
  for (int i = 0; i < kClusterCores; ++i) {
    if ((val >> i) & 1) host_.start_core(i, boot_addr_[i], a.tick());
  }
  return Acc::kOk;
}

std::unique_ptr<Device> make_cluster_ctrl(const DeviceEnv& env) {
  return std::make_unique<ClusterCtrl>(env);
}

}  // namespace gap8emu
