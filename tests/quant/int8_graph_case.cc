#include "int8_graph_case.h"

#include <random>

#include "front/parse.h"
#include "ref/float_ref.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"

namespace at::test {

using namespace quant;

bool quantize_graph_text(const std::string& yaml, const std::string& file, uint32_t seed, int calib,
                         quant::Quantized* q, std::vector<int16_t>* input, std::string* err) {
  Graph g;
  if (!parse_graph_text(yaml, file, &g, err)) return false;
  ref::WeightSet w;
  if (!ref::load_weights(g, "", &w, err)) return false;
  FloatParams fp;
  for (const ref::NodeParams& p : w.nodes) {
    fp.weights.push_back(p.weights_f);
    fp.bias.push_back(p.bias_f);
  }
  const FloatRunner run = [&](const std::vector<float>& x, std::vector<std::vector<float>>* o,
                              std::string* e) { return ref::run_float_real(g, w, x, o, e); };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<CalibInput> inputs(static_cast<size_t>(calib));
  for (CalibInput& c : inputs) {
    c.real.resize(size_t(g.tensor(g.input.tensor)->shape.elems()));
    for (float& v : c.real) v = u(rng);
  }
  if (!quantize(g, fp, run, inputs, QuantizeOptions{}, q, err)) return false;
  std::vector<float> x(size_t(g.tensor(g.input.tensor)->shape.elems()));
  for (float& v : x) v = u(rng);
  const std::vector<int32_t> xq = ref::quantize_input(x, *q->g.tensor(q->g.input.tensor));
  input->assign(xq.begin(), xq.end());
  return true;
}

}  // namespace at::test
