// Ops that move no data or select channels: Constant, Identity, Dropout, Flatten, Reshape,
// Gather, Slice, Split. On constants they fold; on computed tensors they become an alias
// (same layout), a flatten, or channel slices.
#include <limits>

#include "front/onnx/onnx_ops.h"

namespace at::onnx_in {
namespace {

int64_t product(const Dims& d, size_t from, size_t to) {
  int64_t p = 1;
  for (size_t a = from; a < to; ++a) p *= d[a];
  return p;
}

// Output 0 has dims and the values of input 0, whose layout it keeps or flattens.
bool relayout(OpCtx& c, const Val& x, Dims out) {
  if (x.constant) {
    Dense v = *x.constant;
    v.dims = out;
    c.set_constant(0, std::move(v));
    return true;
  }
  if (to_chw(out) == to_chw(x.dims)) {
    c.set_alias(0, c.input(0), std::move(out));
    return true;
  }
  const Chw t = to_chw(out);
  if (t.h != 1 || t.w != 1)
    return c.error("the shape " + dims_str(x.dims) + " -> " + dims_str(out) +
                   " is not supported: only to 2-D [1,N] (a flatten) or keeping C x H x W");
  c.emit(LayerKind::kFlatten);
  c.set_output(0, std::move(out));
  return true;
}

// Normalises an axis of rank r; false when out of range.
bool norm_axis(int64_t* axis, int64_t r) {
  if (*axis < -r || *axis >= r) return false;
  if (*axis < 0) *axis += r;
  return true;
}

// Channels [begin, end) of x on axis (the channel axis) as output k, whose ONNX shape is
// out; the IR shape must be x's with end - begin channels.
bool channel_slice(OpCtx& c, const Dims& x, int64_t begin, int64_t end, int k, Dims out) {
  Chw want = to_chw(x);
  want.c = end - begin;
  if (!(to_chw(out) == want))
    return c.error("the result " + dims_str(out) + " is not a channel range of " + dims_str(x));
  Layer& l = c.emit(LayerKind::kSlice, k);
  l.begin = int(begin);
  l.end = int(end);
  c.set_output(k, std::move(out));
  return true;
}

bool ints_of(OpCtx& c, const Dense& d, const char* what, std::vector<int64_t>* v) {
  if (d.is_float) return c.error(std::string(what) + " must be INT64 or INT32");
  *v = d.i;
  return true;
}

}  // namespace

bool convert_constant(OpCtx& c) {
  if (!c.at_most_outputs(1)) return false;
  Dense v;
  int n = 0;
  if (c.attrs.has("value")) {
    if (!c.get_tensor("value", &v)) return false;
    ++n;
  }
  if (c.attrs.has("value_float")) {
    float f = 0;
    if (!c.get_float("value_float", &f)) return false;
    v = Dense{{}, true, {f}, {}};
    ++n;
  }
  if (c.attrs.has("value_floats")) {
    std::vector<float> f;
    std::string why;
    if (!c.attrs.get_floats("value_floats", &f, &why)) return c.error(why);
    v = Dense{{int64_t(f.size())}, true, f, {}};
    ++n;
  }
  if (c.attrs.has("value_int")) {
    int64_t i = 0;
    if (!c.get_int("value_int", &i)) return false;
    v = Dense{{}, false, {}, {i}};
    ++n;
  }
  if (c.attrs.has("value_ints")) {
    std::vector<int64_t> i;
    if (!c.get_ints("value_ints", &i)) return false;
    v = Dense{{int64_t(i.size())}, false, {}, i};
    ++n;
  }
  if (n != 1) {
    if (n == 0 && c.attrs.unread()) return c.finish();  // names the unsupported attribute
    return c.error("a Constant needs exactly one of value, value_float(s), value_int(s)");
  }
  c.set_constant(0, std::move(v));
  return true;
}

bool convert_identity(OpCtx& c) {
  const Val* x;
  if (!c.need(0, "input", &x) || !c.at_most_outputs(1)) return false;
  return relayout(c, *x, x->dims);
}

bool convert_dropout(OpCtx& c) {
  const Val* x;
  if (!c.need(0, "data", &x) || !c.at_most_outputs(1)) return false;
  float ratio = 0.5f;
  int64_t seed = 0, is_test = 1;
  if (!c.get_float("ratio", &ratio) || !c.get_int("seed", &seed) || !c.get_int("is_test", &is_test))
    return false;
  if (c.has_input(2)) {
    const Dense* t;
    if (!c.need_const(2, "training_mode", &t)) return false;
    if (t->count() != 1 || t->at(0) != 0)
      return c.error("training_mode must be false (inference only)");
  }
  if (c.has_input(1)) {
    const Dense* r;
    if (!c.need_const(1, "ratio", &r)) return false;
  }
  return relayout(c, *x, x->dims);
}

bool convert_flatten(OpCtx& c) {
  const Val* x;
  if (!c.need(0, "input", &x) || !c.at_most_outputs(1)) return false;
  int64_t axis = 1;
  if (!c.get_int("axis", &axis)) return false;
  const int64_t r = int64_t(x->dims.size());
  if (axis < -r || axis > r)
    return c.error("axis " + std::to_string(axis) + " is outside 0.." + std::to_string(r));
  if (axis < 0) axis += r;
  Dims out = {product(x->dims, 0, size_t(axis)), product(x->dims, size_t(axis), size_t(r))};
  if (!x->constant && out[0] != 1)
    return c.error("Flatten at axis " + std::to_string(axis) + " of " + dims_str(x->dims) +
                   " gives " + dims_str(out) + "; only one row (batch 1) is supported");
  return relayout(c, *x, std::move(out));
}

bool convert_reshape(OpCtx& c) {
  const Val* x;
  const Dense* shape;
  if (!c.need(0, "data", &x) || !c.need_const(1, "shape", &shape) || !c.at_most_outputs(1))
    return false;
  int64_t allowzero = 0;
  if (!c.get_int("allowzero", &allowzero)) return false;
  if (allowzero != 0) return c.error("allowzero 1 is not supported");
  std::vector<int64_t> s;
  if (!ints_of(c, *shape, "shape", &s)) return false;
  if (s.size() > 8) return c.error("shape " + dims_str(s) + " has more than 8 dimensions");
  Dims out;
  int infer = -1;
  int64_t known = 1;
  const int64_t total = elem_count(x->dims);
  for (size_t a = 0; a < s.size(); ++a) {
    int64_t d = s[a];
    if (d == 0) {
      if (a >= x->dims.size())
        return c.error("shape " + dims_str(s) + ": a 0 beyond the input's rank");
      d = x->dims[a];
    }
    if (d == -1) {
      if (infer >= 0) return c.error("shape " + dims_str(s) + " has more than one -1");
      infer = int(a);
      d = 1;
    } else if (d < 1 || d > total) {
      return c.error("shape " + dims_str(s) + " has dimension " + std::to_string(d));
    }
    out.push_back(d);
    known *= d;
  }
  if (infer >= 0) {
    if (known == 0 || total % known != 0)
      return c.error("shape " + dims_str(s) + " does not fit " + std::to_string(total) + " values");
    out[size_t(infer)] = total / known;
  }
  if (elem_count(out) != total)
    return c.error("shape " + dims_str(out) + " does not hold the " + std::to_string(total) +
                   " values of " + dims_str(x->dims));
  return relayout(c, *x, std::move(out));
}

bool convert_gather(OpCtx& c) {
  const Val* x;
  const Dense* idx;
  if (!c.need(0, "data", &x) || !c.need_const(1, "indices", &idx) || !c.at_most_outputs(1))
    return false;
  int64_t axis = 0;
  if (!c.get_int("axis", &axis)) return false;
  const Dims& d = x->dims;
  if (d.empty() || !norm_axis(&axis, int64_t(d.size())))
    return c.error("axis " + std::to_string(axis) + " is outside the rank of " + dims_str(d));
  std::vector<int64_t> ix;
  if (!ints_of(c, *idx, "indices", &ix)) return false;
  const int64_t n = d[size_t(axis)];
  for (int64_t& i : ix) {
    if (i < -n || i >= n)
      return c.error("index " + std::to_string(i) + " is outside 0.." + std::to_string(n - 1));
    if (i < 0) i += n;
  }
  Dims out(d.begin(), d.begin() + axis);
  out.insert(out.end(), idx->dims.begin(), idx->dims.end());
  out.insert(out.end(), d.begin() + axis + 1, d.end());
  if (x->constant) {
    const Dense& v = *x->constant;
    const int64_t outer = product(d, 0, size_t(axis)),
                  inner = product(d, size_t(axis) + 1, d.size());
    Dense r;
    r.dims = out;
    r.is_float = v.is_float;
    for (int64_t o = 0; o < outer; ++o)
      for (int64_t i : ix)
        for (int64_t k = 0; k < inner; ++k) {
          const size_t from = size_t((o * n + i) * inner + k);
          if (v.is_float)
            r.f.push_back(v.f[from]);
          else
            r.i.push_back(v.i[from]);
        }
    c.set_constant(0, std::move(r));
    return true;
  }
  if (axis != channel_axis(d))
    return c.error("axis " + std::to_string(axis) + " of " + dims_str(d) +
                   " is not supported: Gather selects channels (axis " +
                   std::to_string(channel_axis(d)) + ")");
  if (idx->dims.size() > 1 || ix.empty())
    return c.error("indices " + dims_str(idx->dims) + " must be a scalar or a non-empty list");
  for (size_t k = 1; k < ix.size(); ++k)
    if (ix[k] != ix[0] + int64_t(k))
      return c.error("indices must be consecutive and increasing (a channel range)");
  return channel_slice(c, d, ix[0], ix[0] + int64_t(ix.size()), 0, std::move(out));
}

bool convert_slice(OpCtx& c) {
  const Dims* x;
  if (!c.need_tensor(0, &x) || !c.at_most_outputs(1)) return false;
  std::vector<int64_t> starts, ends, axes, steps;
  if (c.opset < 10) {
    if (!c.get_ints("starts", &starts) || !c.get_ints("ends", &ends) || !c.get_ints("axes", &axes))
      return false;
  } else {
    const Dense *s, *e, *a, *st;
    if (!c.need_const(1, "starts", &s) || !c.need_const(2, "ends", &e) ||
        !ints_of(c, *s, "starts", &starts) || !ints_of(c, *e, "ends", &ends))
      return false;
    if (c.has_input(3) && (!c.need_const(3, "axes", &a) || !ints_of(c, *a, "axes", &axes)))
      return false;
    if (c.has_input(4) && (!c.need_const(4, "steps", &st) || !ints_of(c, *st, "steps", &steps)))
      return false;
  }
  const int64_t r = int64_t(x->size());
  if (axes.empty())
    for (size_t k = 0; k < starts.size(); ++k) axes.push_back(int64_t(k));
  if (starts.size() != ends.size() || axes.size() != starts.size() ||
      (!steps.empty() && steps.size() != starts.size()))
    return c.error("starts, ends, axes and steps must have the same length");
  const int ch = channel_axis(*x);
  int64_t begin = 0, end = (*x)[size_t(ch)];
  Dims out = *x;
  for (size_t k = 0; k < axes.size(); ++k) {
    int64_t a = axes[k];
    if (!norm_axis(&a, r))
      return c.error("axis " + std::to_string(axes[k]) + " is outside the rank");
    if (!steps.empty() && steps[k] != 1) return c.error("steps other than 1 are not supported");
    const int64_t n = (*x)[size_t(a)];
    auto clamp = [n](int64_t v) {
      if (v < 0) v += n;
      return std::min(std::max<int64_t>(v, 0), n);
    };
    const int64_t b = clamp(starts[k]), e = clamp(ends[k]);
    if (e <= b) return c.error("the slice of axis " + std::to_string(a) + " is empty");
    if (a == ch) {
      begin = b;
      end = e;
    } else if (b != 0 || e != n) {
      return c.error("slicing axis " + std::to_string(a) + " of " + dims_str(*x) +
                     " is not supported: only the channel axis (" + std::to_string(ch) + ")");
    }
    out[size_t(a)] = e - b;
  }
  return channel_slice(c, *x, begin, end, 0, std::move(out));
}

bool convert_split(OpCtx& c) {
  const Dims* x;
  if (!c.need_tensor(0, &x)) return false;
  int64_t axis = 0;
  std::vector<int64_t> split;
  if (!c.get_int("axis", &axis)) return false;
  if (c.opset < 13) {
    if (!c.get_ints("split", &split)) return false;
  } else if (c.has_input(1)) {
    const Dense* s;
    if (!c.need_const(1, "split", &s) || !ints_of(c, *s, "split", &split)) return false;
  }
  if (!norm_axis(&axis, int64_t(x->size())))
    return c.error("axis " + std::to_string(axis) + " is outside the rank of " + dims_str(*x));
  if (axis != channel_axis(*x))
    return c.error("axis " + std::to_string(axis) + " of " + dims_str(*x) +
                   " is not supported: Split divides channels (axis " +
                   std::to_string(channel_axis(*x)) + ")");
  const int64_t n = (*x)[size_t(axis)], parts = c.node.output_size();
  if (split.empty()) {
    if (n % parts != 0)
      return c.error(std::to_string(n) + " channels do not split into " + std::to_string(parts) +
                     " equal parts");
    split.assign(size_t(parts), n / parts);
  }
  int64_t sum = 0;
  for (int64_t s : split) {
    if (s < 1) return c.error("split " + dims_str(split) + " has a part smaller than 1");
    sum += s;
  }
  if (int64_t(split.size()) != parts || sum != n)
    return c.error("split " + dims_str(split) + " does not divide " + std::to_string(n) +
                   " channels into " + std::to_string(parts) + " outputs");
  int64_t at = 0;
  for (int k = 0; k < int(parts); ++k) {
    Dims out = *x;
    out[size_t(axis)] = split[size_t(k)];
    if (!c.node.output(k).empty() &&
        !channel_slice(c, *x, at, at + split[size_t(k)], k, std::move(out)))
      return false;
    at += split[size_t(k)];
  }
  return true;
}

}  // namespace at::onnx_in
