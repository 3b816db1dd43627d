// main.c, the plain program for the target: the input from L3, the network, per-layer
// checksums and statistics, the outputs (the camera application has its own, app_main_emit.h).
#pragma once

#include <string>

#include "codegen/net_ctx.h"

namespace at {

std::string emit_main_c(const NetCtx& c);
// The L3 image's file name in a deployment (<net>_l3.bin): the PMSIS main reads it from flash.
std::string l3_file_name(const NetCtx& c);

// PMSIS programs (main.c, the camera application): the includes, L3_FILE and L3_CHUNK, then
// load_l3(), which copies the L3 image from the flash's file system into HyperRAM, and
// fail(). net: the network's C name, NET its macro prefix.
void emit_pmsis_preamble(CWriter& w, const std::string& net, const std::string& NET, bool camera);
void emit_pmsis_boot_fns(CWriter& w, const std::string& NET);
// The body lines that open the HyperRAM, load the image, open the cluster and start the FC's
// cycle counter (declared: cluster, ram, cluster_conf, ram_conf, l3, l2).
void emit_pmsis_open(CWriter& w, const std::string& NET);

}  // namespace at
