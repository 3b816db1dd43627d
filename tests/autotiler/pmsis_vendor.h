// The compile check of a `generate --api pmsis` output folder against the vendor's PMSIS
// headers (../shared/pmsis_api/include), with the project's implementation parts
// (runtime/pmsis), -Wall -Werror, for the host and, when the cross compiler is there, for
// GAP8: for the tests of DroNet v1 (autotiler/pmsis_test.cc) and PULP-DroNet v2
// (quant/int8_dronet_v2_run_test.cc).
#pragma once

#include <string>
#include <vector>

#include "flow/process.h"

namespace at::test {

// The include flags of a compile against the vendor headers: the project's rt/rt.h before
// the output's bk/include (which holds the kernels' rt.h on the SDK's PMSIS, for a GAP SDK
// build).
inline std::string pmsis_vendor_flags(const std::string& source_dir, const std::string& vendor,
                                      const std::string& out) {
  return " -std=gnu99 -Wall -Werror -DPMSIS_VENDOR_API -I" + out + " -I" + source_dir +
         "/runtime/pmsis/include -I" + source_dir + "/runtime/include -I" + vendor + " -I" + out +
         "/bk/include";
}

// Compiles sources (-c, in dir) with cc, then with the GAP8 cross compiler when there:
// the statuses and outputs, one per compiler that ran.
inline std::vector<ProcessResult> compile_for_host_and_gap8(const std::string& dir,
                                                            const std::string& flags,
                                                            const std::string& sources) {
  std::vector<ProcessResult> out;
  auto sh = [&](const std::string& cmd) {
    ProcessResult r;
    std::string err;
    if (!run_process({"sh", "-c", cmd}, {}, dir, &r, &err)) {
      r.status = -1;
      r.err = err;
    }
    return r;
  };
  out.push_back(sh("cd '" + dir + "' && cc" + flags + " -c " + sources));
  if (sh("command -v riscv64-unknown-elf-gcc").status == 0)
    out.push_back(sh("cd '" + dir +
                     "' && riscv64-unknown-elf-gcc -march=rv32imc_zicsr -mabi=ilp32 "
                     "--specs=picolibc.specs" +
                     flags + " -c " + sources));
  return out;
}

}  // namespace at::test
