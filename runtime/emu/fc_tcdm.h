// The FC's data memory (16 KB, gap8 only): one cycle from the FC, the L2 latency from the
// cluster.
#ifndef GAP8EMU_FC_TCDM_H
#define GAP8EMU_FC_TCDM_H

#include "memory.h"

namespace gap8emu {

class FcTcdm : public Memory {
 public:
  explicit FcTcdm(const DeviceEnv& env);
};

}  // namespace gap8emu

#endif  // GAP8EMU_FC_TCDM_H
