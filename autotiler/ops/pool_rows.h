// What the pools share in both arithmetics (ops/max_pool.cc, ops/int8/pool8.cc): the tiling
// in output rows x channel tiles, whose input tile is the rows' receptive field and whose
// cost feature is the outputs of a core, and the node function that runs it: channel tiles,
// row tiles innermost, the next input tile fetched while a step computes, each output tile
// drained while the next is computed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codegen/bk_call.h"
#include "codegen/node_emit.h"
#include "tiling/build.h"

namespace at {

// The outputs one core computes in a step (the pool rows' cost feature).
int64_t pool_outputs_per_core(const NodeKernel& nk, const StepWork& s);

// Completes t's row and channel tiles over nk (false when its sizes do not fit), its input
// and output tiles in L1 (nk's element bytes) and its cost through compute.
bool complete_pool_rows(const NodeKernel& nk, const CostTable& tab, StepCompute compute, Tiling* t);

// " h=25/2 c=32/1".
std::string pool_rows_label(const Tiling& t);

// What the node function of a pool runs in each step.
struct PoolStep {
  const char* args_type = "";           // the kernel's argument struct
  const char* kernel = "";              // its function
  std::vector<BkArg> args;              // in a step: c0, cn, r, s and the output tile y in scope
  std::vector<std::string> first_step;  // lines before the first step (constants to L1)
};

// The node's fetch function, then its node function (after its head: emit_pool_head).
void emit_pool_rows(CWriter& w, const NodeEmit& e, const PoolStep& step);

}  // namespace at
