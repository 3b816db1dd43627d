// The L3 image (HyperRAM content) of a memory plan: each node's weights and bias at the
// offsets the plan gave them (MemoryPlan::l3), then the input tensor at l3_input_offset,
// little-endian int16, zero elsewhere. The program reads its parameters (and, for a run
// from a file, its input) from this image; the host runtime maps it from a file, gap8-emu
// loads it as HyperRAM.
#pragma once

#include <cstdint>
#include <vector>

#include "ir/graph.h"
#include "memory/memory_plan.h"

namespace at::mem {

// weights[n], biases[n]: node n's parameters in graph order (missing or empty: nothing
// written); input: empty for a program that gets its input elsewhere (the camera). Values
// that would pass the end of the image are left out.
std::vector<uint8_t> l3_image(const Graph& g, const MemoryPlan& mp,
                              const std::vector<std::vector<int16_t>>& weights,
                              const std::vector<std::vector<int16_t>>& biases,
                              const std::vector<int16_t>& input);

// The same from bytes: each node's parameters as the kernels read them (int8 nodes: the
// packed weights, the int32 bias little-endian), the input's bytes (8-bit tensors).
std::vector<uint8_t> l3_image_bytes(const Graph& g, const MemoryPlan& mp,
                                    const std::vector<std::vector<uint8_t>>& weights,
                                    const std::vector<std::vector<uint8_t>>& biases,
                                    const std::vector<uint8_t>& input);

}  // namespace at::mem
