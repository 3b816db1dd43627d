// main.c, the plain program for the target: the input from L3, the network, per-layer
// checksums and statistics, the outputs (the camera application has its own, app_main_emit.h).
#pragma once

#include <string>

#include "codegen/net_ctx.h"

namespace at {

std::string emit_main_c(const NetCtx& c);

}  // namespace at
