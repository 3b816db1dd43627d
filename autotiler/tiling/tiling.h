// Tiling search: for each node kernel independently, every feasible way to run it from L1
// (scheme, tile sizes over output rows H_out, input channels K_in and output channels K_out,
// the L1 buffers that needs), ranked by the cost model; the cheapest is the decision.
//
// Schemes (the paper's section on tiling and parallelisation):
//   spatial      output rows split over the cores; row tiles of any height, input stripes
//                overlapping by the receptive field;
//   feature      output channels split over the cores; full feature maps only (one row tile).
// Linear: spatial = inputs split over the cores, feature = outputs split over the cores.
// ReLU and add: tiles of contiguous elements split over the cores (spatial).
//
// Steps of a conv-like node run kout tile a, row tile t, kin tile j with j innermost; the
// input tile changes every step unless the whole input is resident; weights are resident
// (all output channels), per K_out tile (when K_in is not split) or per step; every buffer
// that is refilled while the cores compute is double-buffered.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "rt/rt.h"
#include "tiling/cost_model.h"
#include "tiling/node_kernel.h"

namespace at {

// L1 the generated code may use: the runtime's L1 heap, i.e. 64 KB of TCDM minus the
// cluster stacks and the runtime's L1 variables (runtime/gap8/gap8.ld checks the figure).
constexpr int64_t kDefaultL1Budget = RT_L1_HEAP_SIZE;
constexpr int64_t kL1Align = 8;

enum class Scheme { kSpatial, kFeature };
const char* to_string(Scheme s);

enum class WeightsMode {
  kNone,      // no weights (pool, relu, add)
  kResident,  // all of them loaded once before the first step
  kPerKout,   // [kout_tile][cin] per K_out tile, prefetched during the previous tile
  kPerStep,   // [kout_tile][kin_tile] every step, prefetched during the previous step
};
const char* to_string(WeightsMode w);

// One L1 buffer of a tiling; copies is 2 where it is double-buffered.
struct L1Buffer {
  std::string name;   // stable C name: in, in2, w, bias, out, acc, scratch
  std::string what;   // for the comment in the generated code
  int64_t bytes = 0;  // one copy, rounded up to kL1Align
  int copies = 1;
  int64_t offset = 0;  // from the start of the node's L1 block
  std::string ctype;   // its C element type; empty: by name (acc int32_t, scratch uint8_t, int16_t)
};

struct TileCost {
  double compute = 0;        // basic kernels on the cores
  double dma_exposed = 0;    // DMA not hidden behind compute
  double fixed = 0;          // tile-loop bookkeeping and DMA set-up on the master core
  ComputeFeatures features;  // compute == the kind's coefficient row . features
  double total() const { return compute + dma_exposed + fixed; }
};

struct Tiling {
  int node = -1;
  OpKind kind = OpKind::kConv;  // the body op
  bool int8 = false;            // the op's int8 kernel row (NodeKernel::int8)
  Scheme scheme = Scheme::kSpatial;
  int cores = 8;
  // conv / pool: final output rows per tile; relu / add: elements per tile.
  int h_tile = 1, n_h = 1;
  int kin_tile = 1, n_kin = 1;    // conv: input channels; linear: inputs
  int kout_tile = 1, n_kout = 1;  // conv / pool: output channels; linear: outputs
  WeightsMode wmode = WeightsMode::kNone;
  bool in_resident = false;  // the input is loaded once, before the first step
  uint32_t scratch = 0;      // kernel scratch bytes (bk_*_buffer_size)
  std::vector<L1Buffer> buffers;
  int64_t l1_bytes = 0;
  TileCost cost;
  double measured = -1;  // cycles measured on the emulator (--measure), or -1

  int64_t steps() const { return int64_t(n_kout) * n_h * n_kin; }
  const L1Buffer* buffer(const std::string& name) const;
  std::string label() const;  // "feature h=25/1 kin=32/1 kout=8/4 w=per_kout"
};

struct TilingPlan;

// Fills *nk for node index n from the op table (every op of the node fuses itself, the body
// op checks the result), or reports (file:line:col: error: ...) a composition the tiler does
// not support.
bool classify_node(const Graph& g, int n, NodeKernel* nk, std::string* err);

// Runs a whole graph with the given tiling of every node on the emulator and returns each
// node's measured cycles (its layer without the L3 transfer); the flow implements it (tiling
// does not depend on the build machinery). Layers run one after the other, each with L1 to
// itself, so one run measures one candidate of every node at once: --measure K costs K runs.
// A candidate set that cannot run (its memory plan overflows L2) is skipped, not fatal:
// measure returns true with node_cycles empty and the reason in *err.
class Measurer {
 public:
  virtual ~Measurer() = default;
  virtual bool measure(const Graph& g, const TilingPlan& p, std::vector<double>* node_cycles,
                       std::string* err) = 0;
};

struct TilingOptions {
  int64_t l1_budget = kDefaultL1Budget;
  int cores = 8;
  const CostTable* table = nullptr;  // nullptr: default_cost_table()
  int measure_k = 0;                 // > 0: measure the K best of each node, keep the fastest
  Measurer* measurer = nullptr;      // required when measure_k > 0 (tile_graph only)
};

struct NodeTiling {
  NodeKernel nk;
  Tiling best;
  std::vector<Tiling> candidates;  // feasible ones, best first
  int64_t considered = 0;          // candidates enumerated (feasible or not)
};

struct TilingPlan {
  int64_t l1_budget = 0;
  int cores = 0;
  std::vector<NodeTiling> nodes;   // per graph node
  std::vector<std::string> notes;  // --measure runs skipped, and why
  int64_t l1_peak() const;
  double predicted_cycles() const;
  bool int8() const;  // every node runs int8 kernels
};

// Every tiling of node n that fits the budget, best first. Fails (naming the node, the
// smallest footprint and the budget) when none fits.
bool enumerate_tilings(const Graph& g, int n, const TilingOptions& opt, NodeTiling* out,
                       std::string* err);

bool tile_graph(const Graph& g, const TilingOptions& opt, TilingPlan* out, std::string* err);

// Re-derives buffers, footprint and cost of a tiling whose scheme and tile sizes are set
// (used by tests and by forced tilings); false if the sizes are invalid for the node.
bool complete_tiling(const NodeKernel& nk, const TilingOptions& opt, Tiling* t);

// Text report: per node the decision, its L1 buffers and cost; with candidates, every
// feasible candidate with its L1 bytes and predicted cycles.
std::string describe(const Graph& g, const TilingPlan& p, bool candidates);

}  // namespace at
