// The network function of the generated C: it follows the memory plan step by step, moving
// each layer's weights L3 -> L2 with the uDMA and running the layer's node kernel on the
// cluster. With weight streaming (memory/weight_streaming.h) it also
//   - prefetches: the reads of a prefetched layer's weights are issued before the previous
//     layer starts (async uDMA) and waited for just before the layer itself starts;
//   - streams chunks: a layer whose weights come in chunks of output channels runs on the
//     cluster asynchronously while the FC refills the two chunk slots in L2; cluster core 0
//     waits for chunk k (net_chunk) before the first L1 weight fetch of a K_out tile in it.
// Without streaming the text is the paper's plain sequence (blocking read, then the layer).
#pragma once

#include <string>
#include <vector>

#include "codegen/api.h"
#include "codegen/c_writer.h"
#include "ir/graph.h"
#include "memory/memory_plan.h"
#include "tiling/tiling.h"

namespace at {

struct NetworkFnInput {
  const Graph& g;
  const TilingPlan& tp;
  const mem::MemoryPlan& mp;
  const std::string& net;                        // C identifier of the network
  const std::vector<std::string>& buffer_macro;  // per memory-plan buffer
  const std::vector<std::string>& tensor_macro;  // per graph tensor (Names::tensor_macro)
  const std::vector<std::string>& node_fn;       // per node
  const Api& api;
};

// "void <net>_run(<API's parameters>uint8_t* l2, <net>_layer_fn on_layer, void* user)",
// wrapped after the API's parameters when longer than a line.
std::string run_signature(const std::string& net, const Api& api);

// Whether any node streams its weights in chunks (the support code is emitted only then).
bool plan_has_chunks(const mem::MemoryPlan& mp);

// Checks the streaming decisions against the tiling: chunks only for ops that stream
// weights (OpDef::streams_weights: conv, linear) whose weights go to L1 per K_out tile or per
// step, whole K_out tiles (of weight rows) per chunk.
bool check_streaming(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                     std::string* err);

// net_stream and net_chunk(): the chunk hand-over between the FC and cluster core 0.
// Emits nothing unless plan_has_chunks(mp).
void emit_stream_support(CWriter& w, const mem::MemoryPlan& mp, const Api& api);

void emit_network_fn(CWriter& w, const NetworkFnInput& in);

}  // namespace at
