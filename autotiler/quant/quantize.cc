#include "quant/quantize.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ops/op.h"
#include "quant/multiplier.h"
#include "quant/params.h"
#include "quant/sqnr.h"
#include "ref/executor.h"

namespace at::quant {
namespace {

bool fail(std::string* err, const std::string& msg) {
  *err = msg;
  return false;
}

// The fixed16 input: pixels as they are (read as p / 2^8), else round(x * 2^frac).
std::vector<int16_t> fixed16_input(const CalibInput& in, int frac) {
  std::vector<int16_t> v;
  if (!in.pixels.empty()) {
    v.assign(in.pixels.begin(), in.pixels.end());
    return v;
  }
  v.resize(in.real.size());
  for (size_t i = 0; i < v.size(); ++i)
    v[i] = int16_t(std::clamp<int64_t>(
        round_half_away(std::clamp(std::ldexp(double(in.real[i]), frac), -1e9, 1e9)), -32768,
        32767));
  return v;
}

std::vector<float> dequantize16(const std::vector<int16_t>& q, int frac) {
  std::vector<float> v(q.size());
  for (size_t i = 0; i < q.size(); ++i) v[i] = float(std::ldexp(double(q[i]), -frac));
  return v;
}

}  // namespace

Estimator default_estimator(Scheme s) {
  return s == Scheme::kInt8 ? Estimator::kPercentile : Estimator::kMinMax;
}

bool run_quantized(const Quantized& q, const CalibInput& in, std::vector<std::vector<float>>* out,
                   std::string* err) {
  const Graph& g = q.g;
  const Tensor* it = g.tensor(g.input.tensor);
  out->assign(g.nodes.size(), {});
  if (it->dtype == DType::kFixed16) {
    ref::RefResult r;
    if (!ref::run_reference(g, q.w, fixed16_input(in, it->frac), &r, err)) return false;
    for (size_t i = 0; i < g.nodes.size(); ++i)
      (*out)[i] = dequantize16(r.outputs[i], g.tensor(g.nodes[i].output)->frac);
    return true;
  }
  std::vector<int32_t> x;
  if (!in.pixels.empty())
    x.assign(in.pixels.begin(), in.pixels.end());
  else
    x = ref::quantize_input(in.real, *it);
  ref::Int8Result r;
  if (!ref::run_int8(g, q.w, x, &r, err)) return false;
  for (size_t i = 0; i < g.nodes.size(); ++i)
    (*out)[i] = ref::dequantize(r.outputs[i], *g.tensor(g.nodes[i].output));
  return true;
}

bool quantize(const Graph& g, const FloatParams& p, const FloatRunner& run_float,
              const std::vector<CalibInput>& calib, const QuantizeOptions& o, Quantized* out,
              std::string* err) {
  if (calib.empty()) return fail(err, "error: no calibration inputs\n");
  if (p.weights.size() != g.nodes.size() || p.bias.size() != g.nodes.size())
    return fail(err, g.file + ": error: the parameters do not belong to this graph\n");
  const int in = tensor_index(g, g.input.tensor);
  if (in < 0) return fail(err, g.file + ": error: the graph has no input tensor\n");
  const bool pixels = !calib[0].pixels.empty();
  for (const CalibInput& c : calib)
    if (c.pixels.empty() != !pixels)
      return fail(err, c.file + ": error: the calibration set mixes images and tensors\n");

  // 1. Ranges of every tensor over the calibration set, in float.
  std::vector<RangeObserver> ranges(g.tensors.size());
  std::vector<int> node_tensor(g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) node_tensor[i] = tensor_index(g, g.nodes[i].output);
  for (const CalibInput& c : calib) {
    std::vector<std::vector<float>> fl;
    if (!run_float(c.real, &fl, err)) return false;
    ranges[size_t(in)].add(c.real);
    for (size_t i = 0; i < g.nodes.size(); ++i) ranges[size_t(node_tensor[i])].add(fl[i]);
  }

  // 2. Types and scales.
  PlanOptions po;
  po.scheme = o.scheme;
  po.estimator = o.estimator.value_or(default_estimator(o.scheme));
  po.percentile = o.percentile;
  po.pixel_input = pixels;
  po.pixel_scale = g.input.pixel_scale > 0 ? g.input.pixel_scale : 1.0 / 255;
  const std::vector<TensorPlan> plan = plan_tensors(g, ranges, po);

  Quantized& q = *out;
  q = Quantized{};
  q.g = g;
  for (size_t t = 0; t < g.tensors.size(); ++t) {
    Tensor& qt = q.g.tensors[t];
    qt.dtype = plan[t].dtype;
    qt.scale = plan[t].dtype == DType::kFixed16 ? 0.f : plan[t].scale;
    qt.frac = plan[t].dtype == DType::kFixed16 ? plan[t].frac : 0;
  }

  // 3. Parameters.
  const bool int8 = o.scheme == Scheme::kInt8;
  q.w.nodes.resize(g.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    Node& n = q.g.nodes[i];
    if (!n.weights && !n.bias) continue;
    const Tensor& ti = *q.g.tensor(n.inputs[0]);
    const Tensor& to = *q.g.tensor(n.output);
    const int rows = n.weights ? to.shape.c : 0;
    if (int8) {
      const Int8Params ip = quantize_int8(p.weights[i], p.bias[i], rows, ti.scale);
      q.w.nodes[i].weights_i8 = ip.weights;
      q.w.nodes[i].bias_i32 = ip.bias;
      if (n.weights) {
        n.weights->dtype = DType::kInt8;
        n.weights->scale = ip.scale;
        n.weights->frac = 0;
      }
      if (n.bias) {
        n.bias->dtype = DType::kInt32;
        n.bias->scale.clear();
        n.bias->frac = 0;
      }
    } else {
      // Pixels read as p / 2^8 stand for p * pixel_scale: the weights take the factor.
      const bool pix = pixels && n.inputs[0] == g.input.tensor;
      const double factor = pix ? po.pixel_scale * 256 : 1.0;
      // The accumulator's real value: twice the largest output seen when nothing follows the
      // body in the node, else the bound |x| <= R_in, sum |w| + |b| of the worst row.
      bool epilogue = false;
      for (const Op& op : n.ops) epilogue = epilogue || op.stage == Stage::kEpilogue;
      double bound = 2 * ranges[size_t(node_tensor[i])].max_abs();
      if (epilogue && n.weights && rows > 0) {
        const std::vector<float>& wv = p.weights[i];
        const size_t per = wv.size() / size_t(rows);
        const double rin = ranges[size_t(tensor_index(g, n.inputs[0]))].max_abs();
        bound = 0;
        for (int r = 0; r < rows; ++r) {
          double l1 = p.bias[i].empty() ? 0 : std::fabs(double(p.bias[i][size_t(r)]));
          for (size_t k = 0; k < per; ++k) l1 += rin * std::fabs(double(wv[size_t(r) * per + k]));
          bound = std::max(bound, l1);
        }
      }
      const Fixed16Params fp = quantize_fixed16(p.weights[i], p.bias[i], to.frac, factor,
                                                max_weight_frac(bound, ti.frac));
      q.w.nodes[i].weights = fp.weights;
      q.w.nodes[i].bias = fp.bias;
      if (n.weights) {
        n.weights->dtype = DType::kFixed16;
        n.weights->frac = fp.frac;
        n.weights->scale.clear();
      }
      if (n.bias) {
        n.bias->dtype = DType::kFixed16;
        n.bias->frac = to.frac;
        n.bias->scale.clear();
      }
      n.mode = Mode::kInt32;
      n.shift = n.weights ? fp.frac + ti.frac - to.frac : 0;
      if (n.shift < 0 || n.shift > 31)
        return fail(err, g.file + ": error: node '" + n.name +
                             "': fixed16 formats give the shift " + std::to_string(n.shift) +
                             " (weights Q" + std::to_string(fp.frac) + ", input Q" +
                             std::to_string(ti.frac) + ", output Q" + std::to_string(to.frac) +
                             "), outside 0..31\n");
    }
  }

  // 4. SQNR of every tensor, the quantised graph against float, over the calibration set.
  std::vector<Sqnr> sq(g.tensors.size());
  for (const CalibInput& c : calib) {
    std::vector<std::vector<float>> fl, qv;
    if (!run_float(c.real, &fl, err)) return false;
    if (!run_quantized(q, c, &qv, err)) return false;
    const Tensor& it = q.g.tensors[size_t(in)];
    const std::vector<float> xin =
        it.dtype == DType::kFixed16
            ? dequantize16(fixed16_input(c, it.frac), it.frac)
            : ref::dequantize(c.pixels.empty()
                                  ? ref::quantize_input(c.real, it)
                                  : std::vector<int32_t>(c.pixels.begin(), c.pixels.end()),
                              it);
    // The pixels' fixed16 value is p / 256: against float compare its real meaning.
    std::vector<float> xin_real = xin;
    if (it.dtype == DType::kFixed16 && !c.pixels.empty())
      for (size_t k = 0; k < xin_real.size(); ++k)
        xin_real[k] = float(c.pixels[k] * po.pixel_scale);
    sq[size_t(in)].add(c.real.data(), xin_real.data(), c.real.size());
    for (size_t i = 0; i < g.nodes.size(); ++i)
      sq[size_t(node_tensor[i])].add(fl[i].data(), qv[i].data(), fl[i].size());
  }
  for (size_t t = 0; t < g.tensors.size(); ++t) {
    TensorRow r;
    r.name = g.tensors[t].name;
    r.dtype = plan[t].dtype;
    r.min = ranges[t].min();
    r.max = ranges[t].max();
    r.range = plan[t].range;
    r.scale = plan[t].scale;
    r.frac = plan[t].frac;
    r.sqnr_db = sq[t].db();
    q.rows.push_back(r);
  }
  return true;
}

std::string format_table(const std::vector<TensorRow>& rows, Scheme s) {
  size_t w = 6;
  for (const TensorRow& r : rows) w = std::max(w, r.name.size());
  char buf[256];
  std::string out;
  std::snprintf(buf, sizeof buf, "%-*s  %-7s  %10s  %10s  %10s  %12s  %8s\n", int(w), "tensor",
                "type", "min", "max", "range", s == Scheme::kInt8 ? "scale" : "Q", "SQNR dB");
  out += buf;
  for (const TensorRow& r : rows) {
    std::string sc;
    if (r.dtype == DType::kFixed16) {
      sc = "Q" + std::to_string(15 - r.frac) + "." + std::to_string(r.frac);
    } else {
      std::snprintf(buf, sizeof buf, "%.6g", double(r.scale));
      sc = buf;
    }
    std::snprintf(buf, sizeof buf, "%-*s  %-7s  %10.4f  %10.4f  %10.4f  %12s  %8s\n", int(w),
                  r.name.c_str(), to_string(r.dtype), double(r.min), double(r.max), r.range,
                  sc.c_str(), format_db(r.sqnr_db).c_str());
    out += buf;
  }
  return out;
}

}  // namespace at::quant
