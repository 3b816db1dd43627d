// Folds the layers that are not ops of the project into their neighbours:
//   batch_norm (BatchNormalization, or Add of a per-channel constant) into the conv or
//   linear before it when that layer feeds nothing else, else a depthwise 1x1 conv;
//   pad (Pad, constant zero) into the window ops that read it (conv; avg_pool, which then
//   counts the padding; max_pool when its input is non-negative).
#pragma once

#include <string>
#include <vector>

#include "front/onnx/layers.h"

namespace at::onnx_in {

// outputs: the graph outputs (a layer writing one is never folded away).
bool fold_layers(Layers* l, OnnxDiag* d);

// Removes layers no graph output depends on.
void drop_dead_layers(Layers* l);

}  // namespace at::onnx_in
