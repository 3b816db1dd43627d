// The work of one bk_conv_q16 call on its slowest core, counted the way the kernel path's
// loops run (basic_kernels/src/conv_*.c): the team's shares of the re-layout of the tile and
// of the weights, of the compute plane (blocks of 4 channels x pixels, channel pairs x rows
// or x quads of pixels) and of the pooling items; the main SIMD steps apart from the
// remainders (channels not in a block of 4, pixels at a row's end) and from the partial sums
// of a call that is not both first and last. The cost model's conv row multiplies these
// counts (tiling/cost_model.h, ConvCoef).
#pragma once

#include "tiling/cost_model.h"

namespace at {

// One call's arguments, as bk_conv_args_t has them.
struct ConvCall {
  int path = 2;  // bk_conv_path()
  int cin = 1, in_h = 1, in_w = 1, cout = 1, out_h = 1, out_w = 1;
  int k = 1, stride = 1, pad_top = 0, pad_bottom = 0, pad_left = 0, pad_right = 0;
  int pool_k = 0, pool_stride = 0;
  bool feature = false, first = true, last = true;
  int cores = 8;
};

// The counts, in ConvCoef's order (ComputeFeatures::v): 1, lanes of the main steps (MACs as
// the SIMD steps run them, zero lanes included), outputs, outputs x input channels (the
// per-channel state update of per_input_channel), input re-layout elements, pooled outputs,
// weight re-layout elements, remainder lanes (slower steps), partial sums (outputs read or
// written as int32 / state between calls), inner-kernel calls (x their loop trips), set-ups
// of a run of steps (a block of channels in one compute call, a run kernel's arguments);
// the last, once per node, is set by the caller (conv_compute: 1 / the node's forks).
// A pooled call of a K_in split runs the path unpooled with its state in acc, and the last
// call then pools the finished sums (bk_conv_q16's pool_finish): its counts are the
// unpooled path's, and pool_finish_reads (a feature past the conv row) the finish's.
ComputeFeatures conv_work(const ConvCall& c);

// The window reads of a pooled split's finish on the slowest core (its last call).
double pool_finish_reads(const ConvCall& c);

// The path's form for a call, which its cost row is also keyed by: HWC 0 (padded HWC), 1
// (1x1, the pixels it reads), 2 (one channel, kx pairs); CHW2 0 (3x3, the V view), 1 (3x3/2
// with interleaved channel pairs), 2 (5x5/2, generated run kernels), 3 (the portable pixel
// loop); 0 for the other paths.
int conv_variant(const ConvCall& c);

}  // namespace at
