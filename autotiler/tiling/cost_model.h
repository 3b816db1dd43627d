// The cost model of the tiling search: predicted cycles of a basic kernel on one tile, of a
// cluster DMA transfer, and the per-tile fixed costs (fork + barrier, DMA set-up, loop
// bookkeeping). Its constants come from a checked-in table (cost_table.inc) that
// `autotiler calibrate` measures on the emulator, so tiling stays deterministic and fast.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "tiling/node_kernel.h"

namespace at {

// Cycles of one fork of a convolution (the slowest core, the fork included): the dot product
// of a row with the counts of the call's work on its slowest core, as the kernel path's loops
// run it (ops/conv_work.h): fixed + per_lane * lanes of the main SIMD steps + per_out *
// outputs + per_out_cin * outputs x input channels (the per-channel state update of
// per_input_channel) + per_in * input re-layout elements + per_pooled * pooled outputs +
// per_w * weight re-layout elements + per_rem_lane * lanes of the remainder steps (channels
// outside a block of 4, a tail of pixels) + per_partial * partial sums (an int32 call that
// is not both first and last reads and writes its accumulators) + per_call * inner-kernel
// calls (times their loop trips) + per_setup * set-ups of a run of steps (a block of 4
// channels in one compute call, a run kernel's arguments) + per_node once per node (its
// first fork runs the kernel's code from a cold instruction cache).
// Rows are per kernel size, stride, mode and the kernel library's path for the call
// (bk_conv_path: direct, HWC, CHW2, 1x1, one-channel 5x5/2): the paths cost differently, and
// a path's row never predicts another's (a one-channel 5x5/1 conv runs CHW2 at 0.7 MAC/cycle,
// not the 4.7 of the one-channel 5x5/2 path).
struct ConvCoef {
  int k = 3, stride = 1;
  int path = 2;     // bk_conv_path()
  int variant = 0;  // the path's form for the layer (ops/conv_work.h, conv_variant)
  Mode mode = Mode::kPerInputChannel;
  double fixed = 0, per_lane = 0, per_out = 0, per_out_cin = 0, per_in = 0, per_pooled = 0;
  double per_w = 0, per_rem_lane = 0, per_partial = 0, per_call = 0, per_setup = 0;
  double per_node = 0;
};

// The compute part of the model is linear in its coefficients: a node's compute cycles are
// the dot product of its coefficient row (ConvCoef in that order; pool: fixed, per_out;
// relu / add: fixed, per_elem; linear: fixed, per_mac, per_out) with the sums of the
// per-fork counts over its steps. Calibration fits the rows to measured cycles.
// A conv's last feature, past its row, is the window reads of a pooled K_in split's finish
// (ops/conv_work.h): a loop of the standalone max-pool's form, costed by its row (pool_per_out
// per 2x2 window), not by the conv row, whose samples rarely hold one.
constexpr int kMaxFeatures = 13;
constexpr int kConvRowFeatures = 12;
struct ComputeFeatures {
  double v[kMaxFeatures] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
};

struct CostTable {
  std::string source;  // how the table was obtained (calibration command, date-free)
  // Cluster DMA L2<->L1: engine time = per_byte * bytes + per_line * 2D lines; each transfer
  // also costs the issuing core dma_setup cycles (command words, wait, bookkeeping).
  double dma_setup = 0, dma_per_byte = 0, dma_per_line = 0;
  double fork = 0;  // one rt_team_fork + implicit barrier on the whole team
  double step = 0;  // tile-loop bookkeeping on the master core per step
  double node = 0;  // per node: the cluster call, the node function's set-up and drain
  std::vector<ConvCoef> conv;
  double pool_fixed = 0, pool_per_out = 0;  // per output pixel (window 2x2 class)
  double relu_fixed = 0, relu_per_elem = 0;
  double add_fixed = 0, add_per_elem = 0;
  double linear_fixed = 0, linear_per_mac = 0, linear_per_out = 0;
  double l3_setup = 0, l3_per_byte = 0;  // uDMA L3 -> L2 (FC), for reports
  // Rows of ops without named fields above, by op name; the op's file says which features
  // its coefficients multiply and what it assumes while its row is missing.
  std::map<std::string, std::vector<double>> rows;
};

// The table compiled into the tool (cost_table.inc).
const CostTable& default_cost_table();

// Cycles of a conv's pooled-split finish (its features past the conv row).
double pool_finish_cycles(const CostTable& t, const ComputeFeatures& f);

// The coefficient row for a conv of kernel size k, stride s, kernel path (bk_conv_path) and
// its variant in mode m: the same mode, the same path and variant, its own row (k, s), else
// the general row of the path and variant (k = stride = 0), else the same k at another
// stride, else the nearest k.
const ConvCoef& conv_coef(const CostTable& t, int k, int stride, int path, int variant, Mode m);

double dma_engine_cycles(const CostTable& t, int64_t bytes, int64_t lines);

// Renders a table as the C++ initializer kept in cost_table.inc.
std::string cost_table_source(const CostTable& t);

}  // namespace at
