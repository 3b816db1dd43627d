#include "soc_eu.h"

#include "address_map.h"

namespace gap8emu {

Acc SocEu::read(Access&, uint32_t, uint32_t off, uint32_t* val) {
  *val = off == kReg_SOC_EU_SW_EVENT ? 0 : other_.get(off);
  return Acc::kOk;
}

Acc SocEu::write(Access& a, uint32_t, uint32_t off, uint32_t val) {
  if (off != kReg_SOC_EU_SW_EVENT) return other_.set(off, val), Acc::kOk;
  host_.raise_fc(kFcEvSoftware, a.tick());
  return Acc::kOk;
}

std::unique_ptr<Device> make_soc_eu(const DeviceEnv& env) {
  return std::make_unique<SocEu>(env);
}

}  // namespace gap8emu
