#include "l2.h"

#include "address_map.h"

namespace gap8emu {

L2Memory::L2Memory(const DeviceEnv& env)
    : Memory(env, kL2Base, kL2Size, env.tm->fc_l2, env.tm->cl_l2, false) {}

std::unique_ptr<Device> make_l2(const DeviceEnv& env) {
  return std::make_unique<L2Memory>(env);
}

}  // namespace gap8emu
