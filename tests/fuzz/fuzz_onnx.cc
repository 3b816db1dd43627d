// libFuzzer target: the ONNX importer on arbitrary bytes. It must never crash, leak, hang or
// let an exception out; a failure always says why, located in the model; an imported graph
// is consistent (every layer's tensors have shapes) and, when small, runs through the float
// reference with the shapes the importer inferred.
#include <cstddef>
#include <cstdint>
#include <string>

#include "front/onnx/convert.h"
#include "front/onnx/import.h"
#include "front/onnx/run_float.h"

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
  at::Graph g;
  FloatParams p;
  if (!import_onnx_bytes(data, size, "fuzz.onnx", ImportOptions{}, &g, &p, &err)) {
    if (err.rfind("fuzz.onnx: ", 0) != 0) __builtin_trap();
    return 0;
  }
  int64_t work = 0;
  for (const at::Tensor& t : g.tensors) work += t.shape.elems();
  for (const auto& w : p.weights) work += int64_t(w.size());
  if (work > (1 << 16)) return 0;  // large graphs: the import is what is fuzzed
  std::vector<float> x(size_t(g.tensor(g.input.tensor)->shape.elems()), 0.5f);
  std::vector<std::vector<float>> outs;
  if (!run_float_graph(g, p, x, &outs, &err)) __builtin_trap();  // inferred shapes disagree
  return 0;
}
