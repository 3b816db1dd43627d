#include "fc_tcdm.h"

#include "address_map.h"

namespace gap8emu {

FcTcdm::FcTcdm(const DeviceEnv& env)
    : Memory(env, kFcMemBase, kFcMemSize, 1, env.tm->cl_l2, false) {}

std::unique_ptr<Device> make_fc_tcdm(const DeviceEnv& env) {
  return std::make_unique<FcTcdm>(env);
}

}  // namespace gap8emu
