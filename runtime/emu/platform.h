// The register-level differences between GAP8 and the open PULP virtual platform's
// "pulp-open" target, as one table (GAP8.md, "Register map"). Nothing else in the emulator
// branches on the platform name.
#ifndef GAP8EMU_PLATFORM_H
#define GAP8EMU_PLATFORM_H

#include <cstdint>
#include <string>

namespace gap8emu {

struct Platform {
  const char* name;
  uint32_t console_base;  // + (cluster << 7) + (core << 3)
  uint32_t console_size;
  uint32_t fc_cluster_id;  // mhartid of the FC = id << 5
  bool fc_mem;             // FC data memory at 0x1B000000
  int mchan_version;       // 6 or 7
  uint16_t csr_pcer, csr_pcmr;
  bool has_mcycle;     // mcycle/minstret (and cycle/instret) CSRs
  bool boot_low_0x80;  // first PC = {boot[31:8], 0x80}
};

// Returns nullptr for an unknown name.
const Platform* find_platform(const std::string& name);
// "gap8|pulp-open", for usage messages.
std::string platform_names();

}  // namespace gap8emu

#endif  // GAP8EMU_PLATFORM_H
