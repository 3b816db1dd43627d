// Pass: weight streaming from L3, decided per node with the reason recorded
// (MemoryPlan::stream). Off unless PlanOptions asks for it.
//
// Chunks (weight_chunk_bytes > 0): a node whose weights exceed the limit streams them in
// chunks of whole output channels (a multiple of the tiling's output-channel tile when
// known), two chunk slots in L2 so the next chunk arrives while the current one is used;
// its L2 buffer becomes two slots + the bias. A node whose out_channel_tile is < 0 (its
// tiling reads all weights at once: resident in L1, or not a conv) is never chunked. The
// generated code follows these decisions (codegen/network_fn.h). Example: DroNet layer 13 (295,168
// bytes of weights, 128 output channels of 2,304 bytes) with a 65,536-byte limit: 5 chunks of 28
// channels, two 64,512-byte slots + 256 bytes of bias instead of 295,424.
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

// mp has buffers, order and weight_buffer filled; fills mp->stream and mp->plan.
bool stream_weights(const Graph& g, const PlanOptions& opt, const Planner& planner, MemoryPlan* mp,
                    std::string* err);

}  // namespace at::mem
