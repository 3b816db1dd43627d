// Pass: weight streaming from L3, decided per node with the reason recorded
// (MemoryPlan::stream). Off unless PlanOptions asks for it.
//
// Chunks (weight_chunk_bytes > 0): a node whose weights exceed the limit streams them in
// chunks of whole weight rows (OpDef::weight_rows: a conv's output channels, a linear
// layer's outputs; a multiple of the tiling's output tile when known), two chunk slots in
// L2 so the next chunk arrives while the current one is used; its L2 buffer becomes two
// slots + the bias. Sizes follow the weights' data type (2 bytes Fixed16, 1 int8). A node
// whose out_channel_tile is < 0 (its tiling reads all weights at once: resident in L1, or
// an op whose weights do not stream) is never chunked. The generated code follows these
// decisions (codegen/network_fn.h). Example: DroNet layer 13 (295,168 bytes of weights, 128
// output channels of 2,304 bytes) with a 65,536-byte limit: 5 chunks of 28 channels, two
// 64,512-byte slots + 256 bytes of bias instead of 295,424. A 4096 x 128 linear layer (1 MB
// of Fixed16 weights, more than L2) with a 16,384-byte limit: chunks of whole output tiles.
//
// Prefetch (prefetch_weights): in execution order, each node's weights buffer is allocated
// one step early (its uDMA overlaps the previous node) when the planned peak stays within
// the room: l2_capacity if set, else the peak without prefetch. Each candidate is checked
// by re-running the planner, so the decision holds for the chosen planner.
#pragma once

#include <string>

#include "ir/graph.h"
#include "memory/memory_plan.h"

namespace at::mem {

// Weight rows per chunk, for rows of row_bytes, output tiles of tile rows and a chunk limit:
// the most whole tiles within the limit, at least one tile. A node streams in chunks only
// when two chunks hold fewer rows than it has.
int64_t chunk_rows(int64_t row_bytes, int64_t tile, int64_t limit);

// mp has buffers, order and weight_buffer filled; fills mp->stream and mp->plan.
bool stream_weights(const Graph& g, const PlanOptions& opt, const Planner& planner, MemoryPlan* mp,
                    std::string* err);

}  // namespace at::mem
