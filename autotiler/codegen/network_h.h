// <net>.h, the network's interface: L2/L3 sizes, per-layer statistics, <net>_run().
#pragma once

#include <string>

#include "codegen/net_ctx.h"

namespace at {

std::string emit_network_h(const NetCtx& c);

}  // namespace at
