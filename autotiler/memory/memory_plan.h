// The memory plan of a tiled graph: which buffers live in L2 when (tensor lifetimes,
// residual bypasses included; each node's weights allocated just before it and freed just
// after), where each one sits (from a Planner), and the L3 image (HyperRAM) that holds the
// weights and, for a run from a file, the input.
//
// Buffers are listed in allocation order: the input first, then per step the node's output
// tensor, then its weights+bias buffer (weights first, bias at the aligned offset after
// them). A tensor lives from its producer's step (the input: step 0) to its last
// consumer's step; a network output to the last step. See planner.h for the event order.
//
// Concat by placement (ops/placement.h): a concat's output is one buffer, live from the step
// of the first producer of a slice to the last reader of any slice or of the output; its
// placed inputs are views into it (tensor_offset), not buffers of their own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "memory/planner.h"
#include "ops/placement.h"

namespace at::mem {

struct PlanOptions {
  std::string planner = "two-stack";
  int64_t l2_capacity = 0;  // bytes available to the plan (the runtime's L2 heap); 0: no limit
  int64_t align = 8;
  // The passes below are all off by default so that the default plan is the paper's.
  // Choose the execution order among the valid topological orders to lower the most bytes
  // live at once (exec_order.h); MemoryPlan::order records it.
  bool reorder = false;
  // Element-wise nodes (ReLU, add) write over an input that dies there (inplace.h);
  // MemoryPlan::inplace records which.
  bool inplace_eltwise = false;
  // Weight streaming (weight_streaming.h).
  bool prefetch_weights = false;   // fetch a node's weights during the previous step if room
  int64_t weight_chunk_bytes = 0;  // > 0: weights larger than this stream in chunks
  // Per node (graph order), output channels of one tile from the tiling; 0 or absent:
  // unknown (chunks then hold whole output channels of any count); < 0: the node's tiling
  // needs all its weights at once (never chunked).
  std::vector<int> out_channel_tile;
  // Per node (graph order), the bytes of its weights and of its bias in L2 and L3 (int8
  // nodes: the packed weights, the int32 bias); absent or < 0: the graph's count of int16.
  std::vector<int64_t> weight_bytes, bias_bytes;
};

// Where one node's parameters sit in the L3 image (weights then bias, each aligned).
struct L3Params {
  int64_t weights_offset = -1, weights_bytes = 0;
  int64_t bias_offset = -1, bias_bytes = 0;
};

// How a node's weights reach L2 (weight streaming; the default is one buffer fetched just
// before the node and freed just after).
struct WeightStream {
  bool prefetched = false;  // buffer allocated one step early; the uDMA runs during it
  int chunks = 1;           // > 1: streamed in chunks, two chunk slots in L2
  int out_channels_per_chunk = 0;
  int64_t chunk_bytes = 0;  // weight bytes of one full chunk (unaligned)
  std::string reason;       // why the planner decided so (deterministic text)
};

struct MemoryPlan {
  std::vector<Buffer> buffers;
  Plan plan;
  std::vector<int> tensor_buffer;  // per graph tensor: index into buffers
  std::vector<int> weight_buffer;  // per node: its weights+bias buffer, or -1
  std::vector<L3Params> l3;        // per node
  int64_t l3_input_offset = 0;     // the input tensor's bytes follow the weights
  int64_t l3_size = 0;             // weights + input
  // Execution order, order[step] = node index (identity unless reorder is on).
  std::vector<int> order;
  // Per node (graph order), its weight streaming; chunks == 1 and !prefetched by default.
  std::vector<WeightStream> stream;
  // Inside a weights+bias buffer, where the bias starts (per node; 0 if none).
  std::vector<int64_t> bias_offset_in_buffer;
  // Per node, the index into its inputs of the input its output overwrites (both tensors
  // map to one buffer in tensor_buffer), or -1 (always -1 unless inplace_eltwise).
  std::vector<int> inplace;
  // Per graph tensor: where it starts in its buffer (0 unless a view), and the tensor whose
  // buffer it is a slice of (the outermost concat output holding it), or -1.
  std::vector<int64_t> tensor_offset;
  std::vector<int> slice_of;
  // Per node: per input of a node that places its inputs (concat), placed or copied and why
  // (ops/placement.h); empty for other nodes.
  std::vector<std::vector<InputPlacement>> placement;
};

// Whether node n places every input (a concat that runs no kernel: nothing to copy).
bool placed_entirely(const MemoryPlan& p, int n);
// Byte offset of tensor t (graph index) in the planned L2 area: its buffer's plus its own.
int64_t tensor_address(const MemoryPlan& p, int t);

// Bytes of node n's weights (bias: of its bias) in L2 and L3 (PlanOptions::weight_bytes).
int64_t param_bytes(const PlanOptions& opt, int n, const Node& nd, bool bias);

bool plan_memory(const Graph& g, const PlanOptions& opt, MemoryPlan* out, std::string* err);

// A per-step table: what lives where, each stack's occupancy (plain text, deterministic).
std::string describe(const Graph& g, const MemoryPlan& p);
// The same as JSON, for reports (deterministic, keys in a fixed order).
std::string describe_json(const Graph& g, const MemoryPlan& p);

// Step of each node (inverse of order) and the bytes each stack (or the offset area)
// occupies at each step: occupancy[step][stack] = highest end of a live buffer on it.
std::vector<int> step_of_node(const MemoryPlan& p);
std::vector<std::vector<int64_t>> occupancy(const MemoryPlan& p);

}  // namespace at::mem
