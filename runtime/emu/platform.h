// The register-level differences between GAP8 and the open PULP virtual platform's
// "pulp-open" target, as one table (GAP8.md, "Register map"). Nothing else in the emulator
// branches on the platform name.
#ifndef GAP8EMU_PLATFORM_H
#define GAP8EMU_PLATFORM_H

#include <cstdint>
#include <string>

namespace gap8emu {

// The address-map differences (console, FC data memory) are rows of address_map.def,
// selected by mask.
struct Platform {
  const char* name;
  uint8_t mask;            // kPlatGap8 or kPlatPulpOpen (address_map.h)
  uint32_t fc_cluster_id;  // mhartid of the FC = id << 5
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
