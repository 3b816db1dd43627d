#include "memory.h"

namespace gap8emu {

Memory::Memory(const DeviceEnv& env, uint32_t base, uint32_t size, uint32_t lat_fc, uint32_t lat_cl,
               bool banked)
    : Device(env), lat_fc_(lat_fc), lat_cl_(lat_cl), banked_(banked) {
  region_.base = base;
  region_.size = size;
  region_.mem.reset(size);
  region_.dec.reset(size / 2);
}

}  // namespace gap8emu
