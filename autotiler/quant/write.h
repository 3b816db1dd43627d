// Writes a quantised graph as OUT/<name>.yaml (front/write_graph.h) with its parameters as
// .npy files in OUT/weights/ (int8 weights, int32 biases; int16 for fixed16), the graph file
// naming its weight folder relative to itself. File names come from the node names, made
// file-name safe ("<index>_<node>.w.npy", ".b.npy"), so they always stay inside OUT/weights.
#pragma once

#include <string>

#include "quant/quantize.h"

namespace at::quant {

// Sets every parameter's file name and the graph's weights folder, then writes. *path: the
// graph file written.
bool write_quantized(Quantized* q, const std::string& out_dir, std::string* path, std::string* err);

}  // namespace at::quant
