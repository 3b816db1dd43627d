// <net>.c: one function per node kernel (each op emits its own, OpDef::emit) with its tile
// loops (double-buffered DMA, one fork of the basic kernel per tile), and the network
// function, which follows the memory plan and marks a region per layer.
#pragma once

#include <string>

#include "codegen/net_ctx.h"

namespace at {

std::string emit_network_c(const NetCtx& c);

}  // namespace at
