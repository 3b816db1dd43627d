#include "l1_tcdm.h"

#include "address_map.h"

namespace gap8emu {

L1Tcdm::L1Tcdm(const DeviceEnv& env) : Memory(env, kL1Base, kL1Size, env.tm->fc_l1, 1, true) {}

std::unique_ptr<Device> make_l1_tcdm(const DeviceEnv& env) {
  return std::make_unique<L1Tcdm>(env);
}

}  // namespace gap8emu
