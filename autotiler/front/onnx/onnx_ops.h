// The ONNX ops the importer supports: THE one table (op type -> conversion). A conversion
// checks the node's inputs and attributes (every one it does not read is an error), infers
// its outputs' shapes, and either folds the node (a constant, an alias) or emits layers.
// An op type not in the table is a located error naming the op type and the opset.
#pragma once

#include <string>
#include <vector>

#include "front/onnx/op_ctx.h"

namespace at::onnx_in {

using ConvertFn = bool (*)(OpCtx&);
struct OnnxOp {
  const char* type;
  ConvertFn convert;
};

const std::vector<OnnxOp>& onnx_ops();
const OnnxOp* find_onnx_op(const std::string& type);

// The conversions, by family (ops_window.cc, ops_activation.cc, ops_linear.cc,
// ops_tensor.cc).
bool convert_conv(OpCtx&);
bool convert_max_pool(OpCtx&);
bool convert_average_pool(OpCtx&);
bool convert_global_average_pool(OpCtx&);
bool convert_pad(OpCtx&);
bool convert_batch_norm(OpCtx&);
bool convert_relu(OpCtx&);
bool convert_clip(OpCtx&);
bool convert_leaky_relu(OpCtx&);
bool convert_sigmoid(OpCtx&);
bool convert_softmax(OpCtx&);
bool convert_add(OpCtx&);
bool convert_sub(OpCtx&);
bool convert_mul(OpCtx&);
bool convert_div(OpCtx&);
bool convert_gemm(OpCtx&);
bool convert_matmul(OpCtx&);
bool convert_concat(OpCtx&);
bool convert_flatten(OpCtx&);
bool convert_reshape(OpCtx&);
bool convert_gather(OpCtx&);
bool convert_slice(OpCtx&);
bool convert_split(OpCtx&);
bool convert_constant(OpCtx&);
bool convert_identity(OpCtx&);
bool convert_dropout(OpCtx&);

}  // namespace at::onnx_in
