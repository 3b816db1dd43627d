#include "quantize_random.h"

#include "front/parse.h"
#include "ref/float_ref.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"

namespace at::test {

bool quantize_random(const Graph& g, int calib_inputs, std::mt19937* rng, quant::Quantized* q,
                     std::vector<float>* input, std::string* err, float lo) {
  ref::WeightSet w;
  if (!ref::load_weights(g, "", &w, err)) return false;
  quant::FloatParams fp;
  for (const ref::NodeParams& p : w.nodes) {
    fp.weights.push_back(p.weights_f);
    fp.bias.push_back(p.bias_f);
  }
  const quant::FloatRunner run = [&](const std::vector<float>& x,
                                     std::vector<std::vector<float>>* o,
                                     std::string* e) { return ref::run_float_real(g, w, x, o, e); };
  std::uniform_real_distribution<float> u(lo, 1);
  std::vector<quant::CalibInput> calib(static_cast<size_t>(calib_inputs));
  const size_t n = size_t(g.tensor(g.input.tensor)->shape.elems());
  for (quant::CalibInput& c : calib) {
    c.real.resize(n);
    for (float& v : c.real) v = u(*rng);
  }
  if (!quant::quantize(g, fp, run, calib, quant::QuantizeOptions{}, q, err)) return false;
  input->resize(n);
  for (float& v : *input) v = u(*rng);
  return true;
}

bool quantize_graph_text(const std::string& yaml, const std::string& file, uint32_t seed, int calib,
                         quant::Quantized* q, std::vector<int16_t>* input, std::string* err,
                         float lo) {
  Graph g;
  if (!parse_graph_text(yaml, file, &g, err)) return false;
  std::mt19937 rng(seed);
  std::vector<float> x;
  if (!quantize_random(g, calib, &rng, q, &x, err, lo)) return false;
  const std::vector<int32_t> xq = ref::quantize_input(x, *q->g.tensor(q->g.input.tensor));
  input->assign(xq.begin(), xq.end());
  return true;
}

}  // namespace at::test
