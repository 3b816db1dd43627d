// The three kinds of network a GAP8 user could not write before the ONNX importer, as ONNX
// models built in C++ (deterministic weights). Tests import them and run them through the
// float reference; the quantisation tests run the same models.
//
//   mobilenet_v1_like    input "image" [1,3,32,32] -> "probs" [1,10]: conv 3x3/2 + BN +
//                        ReLU6, two depthwise 3x3 + BN + ReLU6 / pointwise 1x1 + BN + ReLU6
//                        blocks, global average pool, Flatten, Gemm, Softmax (opset 13)
//   kws_cnn              input "mfcc" [1,1,49,10] -> "probs" [1,12]: conv 10x4 /2x1 with
//                        asymmetric pads + Relu, conv 3x3 + Relu, average pool 2x2 with
//                        ceil_mode, Flatten, Gemm, Softmax (opset 11)
//   residual_concat_net  input "x" [1,3,16,16] -> "y" [1,3]: conv + LeakyRelu stem, a
//                        residual Add, a Concat of two branches on channels, MaxPool, conv
//                        1x1, global average pool, Reshape, MatMul + Add, Sigmoid (opset 12)
#pragma once

#include <string>
#include <vector>

#include "model_builder.h"

namespace at::onnx_test {

struct UserModel {
  std::string name;  // also the graph's name
  ModelBuilder model;
  std::vector<int64_t> input_dims;
  std::string input, output;
};

ModelBuilder mobilenet_v1_like();
ModelBuilder kws_cnn();
ModelBuilder residual_concat_net();
// All three, in the order above.
std::vector<UserModel> user_models();

}  // namespace at::onnx_test
