#include "stub_regs.h"

namespace gap8emu {

std::unique_ptr<Device> make_stub_regs(const DeviceEnv& env) {
  return std::make_unique<StubRegs>(env);
}

}  // namespace gap8emu
