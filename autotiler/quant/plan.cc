#include "quant/plan.h"

#include <algorithm>
#include <cmath>

#include "ops/op.h"
#include "quant/qformat.h"

namespace at::quant {
namespace {

// The nodes reading each tensor.
std::vector<std::vector<size_t>> consumers(const Graph& g) {
  std::vector<std::vector<size_t>> c(g.tensors.size());
  for (size_t i = 0; i < g.nodes.size(); ++i)
    for (const std::string& in : g.nodes[i].inputs) {
      const int t = tensor_index(g, in);
      if (t >= 0 && (c[size_t(t)].empty() || c[size_t(t)].back() != i)) c[size_t(t)].push_back(i);
    }
  return c;
}

double estimated(const RangeObserver& r, const PlanOptions& o, int levels) {
  return r.range(o.estimator, levels, o.percentile);
}

}  // namespace

const char* to_string(Scheme s) {
  return s == Scheme::kInt8 ? "int8" : "fixed16";
}

int tensor_index(const Graph& g, const std::string& name) {
  for (size_t i = 0; i < g.tensors.size(); ++i)
    if (g.tensors[i].name == name) return int(i);
  return -1;
}

int weight_frac(const std::vector<float>& w) {
  double m = 0;
  for (float v : w) m = std::max(m, std::fabs(double(v)));
  return frac_for_range(m);
}

std::vector<TensorPlan> plan_tensors(const Graph& g, const std::vector<RangeObserver>& ranges,
                                     const PlanOptions& o) {
  std::vector<TensorPlan> p(g.tensors.size());
  std::vector<bool> nonneg(g.tensors.size(), false);
  const auto readers = consumers(g);
  const bool int8 = o.scheme == Scheme::kInt8;

  // A tensor's own range, capped when every reader caps its input (a sigmoid saturates).
  // The range each tensor's readers need: a capping reader (sigmoid) its cap, a reader that
  // passes values through (slice, flatten, max-pool) what its own output needs, any other
  // reader everything; a graph output its own range. Back to front, so readers come first.
  // (PULP-DroNet v2: the Gemm's two outputs are sliced apart, one into a sigmoid.)
  const double kAll = INFINITY;
  std::vector<double> need(g.tensors.size(), 0.0);
  for (const std::string& out : g.outputs)
    if (const int t = tensor_index(g, out); t >= 0)
      need[size_t(t)] = estimated(ranges[size_t(t)], o, 127);
  for (size_t k = g.nodes.size(); k-- > 0;) {
    const Node& n = g.nodes[k];
    const OpDef* d = body_def(n);
    const int out = tensor_index(g, n.output);
    double c = kAll;
    if (d && d->quant_input_cap > 0)
      c = d->quant_input_cap;
    else if (d && d->quant_scale == OpDef::QuantScale::kInput && !d->quant_clamps && out >= 0)
      c = need[size_t(out)];
    for (const std::string& in : n.inputs)
      if (const int t = tensor_index(g, in); t >= 0) need[size_t(t)] = std::max(need[size_t(t)], c);
  }

  auto own_range = [&](size_t t, int levels) {
    double r = estimated(ranges[t], o, levels);
    if (need[t] > 0 && need[t] < kAll) r = std::min(r, need[t]);
    // Read only by clamps: their outputs' ranges are enough.
    bool clamped = !readers[t].empty();
    double after = 0;
    for (size_t n : readers[t]) {
      const OpDef* d = body_def(g.nodes[n]);
      const int out = tensor_index(g, g.nodes[n].output);
      if (!d || !d->quant_clamps || out < 0 || g.nodes[n].ops.size() != 1) {
        clamped = false;
        break;
      }
      after = std::max(after, estimated(ranges[size_t(out)], o, levels));
    }
    if (clamped && after > 0) r = std::min(r, after);
    return r;
  };
  auto set_own = [&](size_t t) {
    TensorPlan& tp = p[t];
    if (int8) {
      tp.dtype = nonneg[t] ? DType::kUint8 : DType::kInt8;
      const int levels = nonneg[t] ? 255 : 127;
      tp.range = own_range(t, levels);
      // A tensor that was always 0 still needs a positive scale.
      tp.scale = float((tp.range > 0 ? tp.range : 1.0) / levels);
    } else {
      tp.dtype = DType::kFixed16;
      tp.range = own_range(t, 32767);
      tp.frac = frac_for_range(tp.range);
    }
  };

  // The input.
  const int in = tensor_index(g, g.input.tensor);
  if (in >= 0) {
    const size_t t = size_t(in);
    if (o.pixel_input) {
      nonneg[t] = true;
      if (int8) {
        p[t].dtype = DType::kUint8;
        p[t].scale = float(o.pixel_scale);
        p[t].range = 255 * o.pixel_scale;
      } else {
        // Pixels go in unchanged as int16 p read as p / 2^8 (the first layer's weights take the
        // difference to the pixel scale: quant/params.h).
        p[t].dtype = DType::kFixed16;
        p[t].frac = 8;
        p[t].range = 255 * o.pixel_scale;
      }
    } else {
      nonneg[t] = false;
      set_own(t);
    }
  }

  for (const Node& n : g.nodes) {
    const int ti = tensor_index(g, n.output);
    if (ti < 0) continue;
    const size_t t = size_t(ti);
    bool v = true;
    for (const std::string& i : n.inputs) {
      const int k = tensor_index(g, i);
      v = v && k >= 0 && nonneg[size_t(k)];
    }
    for (const Op& op : n.ops)
      if (op.stage != Stage::kPrologue) v = op_def(op.kind).nonnegative(op, v);
    // int8: a tensor read only by clamps to >= 0 (relu, clip(0, 6)) never shows its negative
    // values: uint8 (a bit more), and its clamps then run in its producer (tiling/fuse8.h).
    // Only where the producer requantises (its own scale): the others pass values through.
    const OpDef* body = body_def(n);
    if (int8 && !v && !readers[t].empty() && body && body->quant_scale == OpDef::QuantScale::kOwn) {
      bool clamped = true;
      for (size_t r : readers[t]) {
        const Node& rn = g.nodes[r];
        const OpDef* d = body_def(rn);
        clamped = clamped && d && d->quant_clamps && rn.ops.size() == 1 &&
                  d->nonnegative(rn.ops[0], false);
      }
      v = clamped;
    }
    nonneg[t] = v;
    const int first = n.inputs.empty() ? -1 : tensor_index(g, n.inputs[0]);
    const OpDef::QuantScale qs = body ? body->quant_scale : OpDef::QuantScale::kOwn;
    // A clamp whose bounds lie outside its input's range (clip to [-3, -2] of values in
    // [-1, 1]) makes values the input's scale does not cover: it gets its own scale. Measured
    // on the observed values of both: the input's scale may cover less than its largest
    // value (the estimator cuts outliers), and a clamp inside the range then saturates the
    // same outliers in the input's type.
    const bool outside = first >= 0 && int8 && body && body->quant_clamps &&
                         ranges[t].max_abs() > 1.01 * ranges[size_t(first)].max_abs();
    if (qs == OpDef::QuantScale::kInput && first >= 0 && !outside) {
      p[t] = p[size_t(first)];
      if (int8) p[t].dtype = v ? DType::kUint8 : DType::kInt8;
    } else if (qs == OpDef::QuantScale::kUnit) {
      if (int8) {
        p[t].dtype = DType::kUint8;
        p[t].scale = 1.0f / 256;
        p[t].range = 1;
      } else {
        p[t].dtype = DType::kFixed16;
        p[t].range = 1;
        p[t].frac = frac_for_range(1.0);
      }
    } else {
      set_own(t);
    }
    // Concat: an input read by nothing else takes the output's scale, so concat places it.
    if (int8 && body && body->int8_inputs_share)
      for (const std::string& i : n.inputs) {
        const int k = tensor_index(g, i);
        if (k < 0 || k == in || readers[size_t(k)].size() != 1) continue;
        const OpDef* pd = body_def(g.nodes[size_t(g.producer(i))]);
        if (pd && pd->quant_scale != OpDef::QuantScale::kOwn) continue;
        p[size_t(k)].scale = p[t].scale;
      }
  }

  if (!int8) {
    // Formats that must agree take the smallest: an op keeping its input's format, an add's
    // or concat's inputs and output. Repeated to a fixed point (fracs only decrease).
    for (bool changed = true; changed;) {
      changed = false;
      auto meet = [&](std::vector<size_t> ts) {
        int f = 15;
        for (size_t t : ts) f = std::min(f, p[t].frac);
        for (size_t t : ts)
          if (p[t].frac != f) {
            p[t].frac = f;
            changed = true;
          }
      };
      for (const Node& n : g.nodes) {
        const OpDef* body = body_def(n);
        if (!body) continue;
        std::vector<size_t> ts;
        const int t = tensor_index(g, n.output);
        // Fixed16 ops without weights keep their input's format unless they set their own
        // (free_frac: sigmoid, softmax).
        const bool keeps = body->quant_scale == OpDef::QuantScale::kInput ||
                           (!body->has_weights && !body->free_frac);
        if (keeps || body->fixed16_inputs_share) {
          ts.push_back(size_t(t));
          for (size_t k = 0; k < (body->fixed16_inputs_share ? n.inputs.size() : 1); ++k)
            ts.push_back(size_t(tensor_index(g, n.inputs[k])));
          meet(ts);
        }
      }
    }
  }
  return p;
}

}  // namespace at::quant
