// main.c, the plain program for the target: the input from L3, the network, per-layer
// checksums and statistics, the outputs (the camera application has its own, app_main_emit.h).
#pragma once

#include <string>

#include "codegen/net_ctx.h"

namespace at {

std::string emit_main_c(const NetCtx& c);
// The L3 image's file name in a deployment (<net>_l3.bin): the PMSIS main reads it from flash.
std::string l3_file_name(const NetCtx& c);

}  // namespace at
