// libFuzzer target: the ONNX importer on arbitrary bytes. It must never crash, leak, hang or
// let an exception out; a failure always says why, located in the model; on success every
// layer's tensors have shapes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "front/onnx/convert.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace at::onnx_in;
  Net net;
  std::string err;
  if (!read_model_bytes(data, size, "fuzz.onnx", &net, &err)) {
    if (err.rfind("fuzz.onnx: ", 0) != 0) __builtin_trap();
    return 0;
  }
  OnnxDiag d("fuzz.onnx");
  Layers ls;
  if (!convert(net, &ls, &d)) {
    if (d.str().rfind("fuzz.onnx: ", 0) != 0) __builtin_trap();
    return 0;
  }
  for (const Layer& l : ls.layers) {
    if (!ls.dims(l.output)) __builtin_trap();
    for (const std::string& in : l.inputs)
      if (!ls.dims(in)) __builtin_trap();
  }
  return 0;
}
