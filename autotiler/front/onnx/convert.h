// A checked Net -> Layers: every node in topological order through its row of the op table
// (onnx_ops.h), shapes inferred on the way, constants folded; then fold_layers; then the
// graph outputs named as in the model.
#pragma once

#include "front/onnx/layers.h"
#include "front/onnx/model.h"

namespace at::onnx_in {

bool convert(const Net& net, Layers* out, OnnxDiag* d);

}  // namespace at::onnx_in
