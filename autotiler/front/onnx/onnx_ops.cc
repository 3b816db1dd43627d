#include "front/onnx/onnx_ops.h"

namespace at::onnx_in {

const std::vector<OnnxOp>& onnx_ops() {
  static const std::vector<OnnxOp> kOps = {
      {"Conv", convert_conv},
      {"MaxPool", convert_max_pool},
      {"AveragePool", convert_average_pool},
      {"GlobalAveragePool", convert_global_average_pool},
      {"Pad", convert_pad},
      {"BatchNormalization", convert_batch_norm},
      {"Relu", convert_relu},
      {"Clip", convert_clip},
      {"LeakyRelu", convert_leaky_relu},
      {"Sigmoid", convert_sigmoid},
      {"Softmax", convert_softmax},
      {"Add", convert_add},
      {"Sub", convert_sub},
      {"Mul", convert_mul},
      {"Div", convert_div},
      {"Gemm", convert_gemm},
      {"MatMul", convert_matmul},
      {"Concat", convert_concat},
      {"Flatten", convert_flatten},
      {"Reshape", convert_reshape},
      {"Gather", convert_gather},
      {"Slice", convert_slice},
      {"Split", convert_split},
      {"Constant", convert_constant},
      {"Identity", convert_identity},
      {"Dropout", convert_dropout},
  };
  return kOps;
}

const OnnxOp* find_onnx_op(const std::string& type) {
  for (const OnnxOp& o : onnx_ops())
    if (type == o.type) return &o;
  return nullptr;
}

}  // namespace at::onnx_in
