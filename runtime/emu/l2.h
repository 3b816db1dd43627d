// L2: 512 KB shared by the FC and the cluster, behind the SoC interconnect (GAP8.md: 6
// cycles from the FC, 16 from a cluster core).
#ifndef GAP8EMU_L2_H
#define GAP8EMU_L2_H

#include "memory.h"

namespace gap8emu {

class L2Memory : public Memory {
 public:
  explicit L2Memory(const DeviceEnv& env);
};

}  // namespace gap8emu

#endif  // GAP8EMU_L2_H
