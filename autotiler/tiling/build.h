// The pieces every op's tiling is built from (ops/<op>.cc): tile sizes worth trying, the L1
// buffers and their layout, and the cost of a node from its step structure. They know no op:
// what differs between ops comes in as parameters.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tiling/cost_model.h"
#include "tiling/node_kernel.h"
#include "tiling/tiling.h"

namespace at {

int ceil_div(int64_t a, int64_t b);

// Tile sizes worth trying for a dimension of size d: the smallest size for each tile count,
// descending.
std::vector<int> tile_sizes(int d);

// The (size, count) pairs of a dimension d cut in tiles of t: the full ones and the rest.
struct Part {
  int size;
  int count;
};
std::vector<Part> parts(int d, int t);

// Appends an L1 buffer of bytes (rounded up to kL1Align) unless bytes is 0.
void add_buffer(Tiling* t, const char* name, const std::string& what, int64_t bytes, int copies);
// Places the buffers one after the other and sets t->l1_bytes (complete_tiling does, after
// the op's complete).
void layout(Tiling* t);

// Largest input stripe (rows) over the row tiles, and the largest conv row count.
void max_rows(const NodeKernel& nk, int h_tile, int n_h, int* in_rows, int* conv_rows);

// The weights of a conv-like node's steps (n_kout, n_kin, n_h set): all of them resident for
// one K_out tile (with a K_in split only when several row tiles re-read them), else per K_out
// tile without a K_in split, else per step.
WeightsMode conv_weights_mode(const Tiling& t);

// Every (scheme, rows, channels) tiling of a node with output rows: spatial with any row
// tile, feature with whole maps; kin: the K_in tile sizes to try, or empty for none.
std::vector<Tiling> row_channel_tilings(const NodeKernel& nk, bool kin_split);

// Whole maps in tiles of channels over the cores (global pools): every channel tile size.
std::vector<Tiling> channel_tilings(const NodeKernel& nk);
// Completes such a tiling's tile counts (false when its channel tile does not fit nk); the
// input is resident when one tile holds every channel.
bool complete_channel_tiles(const NodeKernel& nk, Tiling* t);

// " <dim>=<tile>/<count>", the pieces of Tiling::label(): " h=25/2".
std::string tiles(const char* dim, int tile, int count);

double dot(const double* coef, int n, const ComputeFeatures& f);

// One step's compute of a node: kout_n output channels, out_rows final output rows
// (conv_rows before pooling) from in_rows input rows of kin_n input channels; steps: the
// node's forks (a cost once per node, the first fork's cold instruction cache, is 1 / steps
// of every fork's).
struct StepWork {
  Scheme scheme;
  int cores;
  int kout_n, out_rows, conv_rows, in_rows, kin_n;
  int64_t steps = 1;
};
using StepCompute = double (*)(const NodeKernel& nk, const CostTable& tab, const StepWork& s,
                               ComputeFeatures* f);

// Cost of a node whose steps run K_out tile, row tile, K_in tile (innermost), from the
// transfers of its tiles and the compute of each step. nk's shapes are the loop's view: a
// linear layer is a 1x1 map of nin channels. kin_is_kout: the input tile is the output's
// channels (pooling), there is no K_in loop. w_pieces: the weights of a K_in split lie in L2
// as the steps read them (packed per step: one piece each, all of them one piece), not as
// lines of the whole [cout][cin] array to gather.
void cost_steps(const NodeKernel& nk, const CostTable& tab, bool kin_is_kout, StepCompute compute,
                Tiling* t, bool w_pieces = false);

// An element-wise node (relu, add): tiles of h_tile contiguous elements split over the
// cores, computed in place in the input tile(s); `inputs` inputs, compute fixed + per_elem
// * elements per core; elem_bytes 2 (Fixed16) or 1 (int8: the buffers are uint8_t).
std::vector<Tiling> eltwise_tilings(const NodeKernel& nk, int elem_bytes = 2);
bool complete_eltwise(const NodeKernel& nk, const CostTable& tab, int inputs, double fixed,
                      double per_elem, Tiling* t, int elem_bytes = 2);
std::string eltwise_label(const Tiling& t);

}  // namespace at
