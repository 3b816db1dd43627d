#include "tiling/node_kernel.h"

#include <algorithm>

namespace at {

const char* to_string(KernelKind k) {
  switch (k) {
    case KernelKind::kConv:
      return "conv";
    case KernelKind::kPool:
      return "max_pool";
    case KernelKind::kRelu:
      return "relu";
    case KernelKind::kAdd:
      return "add";
    case KernelKind::kLinear:
      return "linear";
  }
  return "?";
}

namespace {

bool fail(const Graph& g, const Node& nd, const std::string& msg, std::string* err) {
  const Loc& l = nd.loc;
  std::string file = l.file.empty() ? g.file : l.file;
  *err = file + ":" + std::to_string(l.line) + ":" + std::to_string(l.col) + ": error: node '" +
         nd.name + "': " + msg;
  return false;
}

}  // namespace

bool classify_node(const Graph& g, int n, NodeKernel* nk, std::string* err) {
  const Node& nd = g.nodes[size_t(n)];
  *nk = NodeKernel{};
  nk->node = n;
  nk->mode = nd.mode;
  nk->shift = nd.shift;
  if (nd.inputs.empty()) return fail(g, nd, "has no input", err);
  const Tensor* in = g.tensor(nd.inputs[0]);
  const Tensor* out = g.tensor(nd.output);
  if (!in || !out) return fail(g, nd, "unknown input or output tensor", err);
  nk->in = in->shape;
  nk->out = out->shape;
  nk->conv_out = out->shape;
  bool conv = false, pool = false, add = false, linear = false, relu = false, bias = false;
  for (const Op& op : nd.ops) {
    switch (op.kind) {
      case OpKind::kSetBias:
        bias = true;
        break;
      case OpKind::kConv:
        conv = true;
        nk->k = op.k;
        nk->stride = op.stride;
        nk->pad = op.pad;
        break;
      case OpKind::kMaxPool:
        pool = true;
        nk->pool_k = op.k;
        nk->pool_stride = op.stride;
        break;
      case OpKind::kRelu:
        relu = true;
        break;
      case OpKind::kAdd:
        add = true;
        break;
      case OpKind::kLinear:
        linear = true;
        break;
    }
  }
  nk->relu = relu;
  nk->has_bias = nd.bias.has_value() && (bias || linear);
  const int kinds = int(conv) + int(add) + int(linear);
  if (kinds > 1 || (pool && (add || linear)) || (bias && !conv))
    return fail(g, nd, "unsupported composition of basic kernels", err);
  if (conv) {
    nk->kind = KernelKind::kConv;
    if (!nd.weights) return fail(g, nd, "conv without weights", err);
    nk->conv_out.c = out->shape.c;
    nk->conv_out.h = (in->shape.h + 2 * nk->pad - nk->k) / nk->stride + 1;
    nk->conv_out.w = (in->shape.w + 2 * nk->pad - nk->k) / nk->stride + 1;
    if (pool) {
      if (nk->pool_k <= 0 || nk->pool_stride <= 0) return fail(g, nd, "bad max_pool", err);
      if ((nk->conv_out.h - nk->pool_k) / nk->pool_stride + 1 != out->shape.h ||
          (nk->conv_out.w - nk->pool_k) / nk->pool_stride + 1 != out->shape.w)
        return fail(g, nd, "output shape does not match conv + max_pool", err);
    } else if (nk->conv_out != out->shape) {
      return fail(g, nd, "output shape does not match the conv", err);
    }
    nk->macs = nk->conv_out.elems() * in->shape.c * nk->k * nk->k;
  } else if (linear) {
    nk->kind = KernelKind::kLinear;
    if (!nd.weights) return fail(g, nd, "linear without weights", err);
    nk->macs = out->shape.elems() * in->shape.elems();
  } else if (add) {
    nk->kind = KernelKind::kAdd;
    if (nd.inputs.size() != 2) return fail(g, nd, "add needs two inputs", err);
    const Tensor* in2 = g.tensor(nd.inputs[1]);
    if (!in2 || in2->shape != in->shape || out->shape != in->shape)
      return fail(g, nd, "add operands and output must have the same shape", err);
  } else if (pool) {
    nk->kind = KernelKind::kPool;
    if (nk->pool_k <= 0 || nk->pool_stride <= 0) return fail(g, nd, "bad max_pool", err);
  } else if (relu) {
    nk->kind = KernelKind::kRelu;
    if (out->shape.elems() != in->shape.elems())
      return fail(g, nd, "relu output must have the input's shape", err);
  } else {
    return fail(g, nd, "no basic kernel to run", err);
  }
  return true;
}

RowSpan row_span(const NodeKernel& nk, int o0, int o1) {
  RowSpan r;
  // Final output rows -> conv (pre-pool) rows.
  int c0 = o0, c1 = o1;
  if (nk.pool_k > 0) {
    c0 = o0 * nk.pool_stride;
    c1 = (o1 - 1) * nk.pool_stride + nk.pool_k;
  }
  r.conv_rows = c1 - c0;
  if (nk.kind == KernelKind::kPool) {
    r.in_y0 = c0;
    r.in_rows = c1 - c0;
    return r;
  }
  // Conv rows -> input rows, with virtual zero rows where the window leaves the map.
  const int y0 = c0 * nk.stride - nk.pad;
  const int y1 = (c1 - 1) * nk.stride - nk.pad + nk.k;  // exclusive
  r.in_y0 = std::max(0, y0);
  const int end = std::min(nk.in.h, y1);
  r.in_rows = end - r.in_y0;
  r.pad_top = r.in_y0 - y0;
  r.pad_bottom = y1 - end;
  return r;
}

}  // namespace at
