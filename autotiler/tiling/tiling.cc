#include "tiling/tiling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "ops/op.h"
#include "tiling/build.h"

namespace at {

std::string Tiling::label() const {
  return to_string(scheme) + kernel_def(kind, int8).label(*this);
}

bool classify_node(const Graph& g, int n, NodeKernel* nk, std::string* err) {
  const Node& nd = g.nodes[size_t(n)];
  auto fail = [&](const std::string& msg) {
    const Loc& l = nd.loc;
    std::string file = l.file.empty() ? g.file : l.file;
    *err = file + ":" + std::to_string(l.line) + ":" + std::to_string(l.col) + ": error: node '" +
           nd.name + "': " + msg;
    return false;
  };
  *nk = NodeKernel{};
  nk->node = n;
  nk->mode = nd.mode;
  nk->shift = nd.shift;
  if (nd.inputs.empty()) return fail("has no input");
  const Tensor* in = g.tensor(nd.inputs[0]);
  const Tensor* out = g.tensor(nd.output);
  if (!in || !out) return fail("unknown input or output tensor");
  nk->in = in->shape;
  nk->out = out->shape;
  nk->conv_out = out->shape;
  const OpDef* body = body_def(nd);
  if (!body) return fail("no basic kernel to run");
  nk->kind = body->kind;
  // A node runs in fixed16 or in int8 (docs/arithmetic.md): every tensor it touches has
  // the one arithmetic.
  auto is8 = [](const Tensor* t) { return t->dtype == DType::kInt8 || t->dtype == DType::kUint8; };
  nk->int8 = is8(out);
  for (const std::string& name : nd.inputs) {
    const Tensor* t = g.tensor(name);
    if (!t) return fail("unknown input tensor '" + name + "'");
    if (nk->int8 ? !is8(t) : t->dtype != DType::kFixed16)
      return fail("tensor '" + name + "' is " + to_string(t->dtype) +
                  ": the GAP8 code generator takes fixed16 nodes or int8/uint8 nodes");
  }
  if (!nk->int8 && out->dtype != DType::kFixed16)
    return fail("tensor '" + out->name + "' is " + to_string(out->dtype) +
                ": the GAP8 code generator takes fixed16 nodes or int8/uint8 nodes");
  if (!nk->int8 && !body->codegen)
    return fail("op '" + std::string(to_string(body->kind)) +
                "' is not supported by the GAP8 code generator yet");
  if (nk->int8) {
    body = &kernel_def(body->kind, true);
    if (!body->int8_row)
      return fail("op '" + std::string(to_string(body->kind)) +
                  "' on int8 tensors is not supported by the GAP8 code generator yet");
    nk->in_unsigned = in->dtype == DType::kUint8;
    nk->in_scale = double(in->scale);
    if (nd.inputs.size() > 1) {
      const Tensor* in2 = g.tensor(nd.inputs[1]);
      nk->in2_unsigned = in2->dtype == DType::kUint8;
      nk->in2_scale = double(in2->scale);
    }
    nk->out_unsigned = out->dtype == DType::kUint8;
    nk->out_scale = double(out->scale);
    nk->lo = nk->out_unsigned ? 0 : -128;
    nk->hi = nk->out_unsigned ? 255 : 127;
  }
  for (const Op& op : nd.ops) {
    const std::vector<OpKind>& around =
        op.stage == Stage::kPrologue ? body->prologues : body->epilogues;
    if (op.stage != Stage::kBody &&
        std::find(around.begin(), around.end(), op.kind) == around.end())
      return fail("unsupported composition of basic kernels");
    if (op.stage == Stage::kBody && &op != body_op(nd))
      return fail("unsupported composition of basic kernels");
    kernel_def(op.kind, nk->int8).fuse(op, nk);
  }
  nk->has_bias = nk->has_bias && nd.bias.has_value();
  std::string why;
  if (!body->check_kernel(g, nd, nk, &why)) return fail(why);
  return true;
}

bool complete_tiling(const NodeKernel& nk, const TilingOptions& opt, Tiling* t) {
  const CostTable& tab = opt.table ? *opt.table : default_cost_table();
  t->node = nk.node;
  t->kind = nk.kind;
  t->int8 = nk.int8;
  t->cores = opt.cores;
  t->buffers.clear();
  t->scratch = 0;
  if (!kernel_def(nk.kind, nk.int8).complete(nk, tab, t)) return false;
  layout(t);
  return true;
}

namespace {

// Best first: predicted cycles, then fewer L1 bytes, then a fixed order of the parameters.
bool better(const Tiling& a, const Tiling& b) {
  const double ca = a.measured >= 0 ? a.measured : a.cost.total();
  const double cb = b.measured >= 0 ? b.measured : b.cost.total();
  if (ca != cb) return ca < cb;
  return std::make_tuple(a.l1_bytes, int(a.scheme), -a.h_tile, -a.kout_tile, -a.kin_tile) <
         std::make_tuple(b.l1_bytes, int(b.scheme), -b.h_tile, -b.kout_tile, -b.kin_tile);
}

}  // namespace

bool enumerate_tilings(const Graph& g, int n, const TilingOptions& opt, NodeTiling* out,
                       std::string* err) {
  *out = NodeTiling{};
  if (!classify_node(g, n, &out->nk, err)) return false;
  const NodeKernel& nk = out->nk;
  int64_t smallest = -1;
  auto consider = [&](Tiling t) {
    if (!complete_tiling(nk, opt, &t)) return;
    ++out->considered;
    if (smallest < 0 || t.l1_bytes < smallest) smallest = t.l1_bytes;
    if (t.l1_bytes <= opt.l1_budget) out->candidates.push_back(std::move(t));
  };
  const OpDef& d = kernel_def(nk.kind, nk.int8);
  for (const Tiling& t : d.candidates(nk)) consider(t);
  const auto fallback = [&](const Tiling& t) { return d.fallback(t); };
  if (!std::all_of(out->candidates.begin(), out->candidates.end(), fallback))
    out->candidates.erase(std::remove_if(out->candidates.begin(), out->candidates.end(), fallback),
                          out->candidates.end());
  if (out->candidates.empty()) {
    const Node& nd = g.nodes[size_t(n)];
    std::string file = nd.loc.file.empty() ? g.file : nd.loc.file;
    *err = file + ":" + std::to_string(nd.loc.line) + ":" + std::to_string(nd.loc.col) +
           ": error: node '" + nd.name + "' fits no tiling in L1: the smallest footprint is " +
           std::to_string(smallest) + " bytes, the budget " + std::to_string(opt.l1_budget) +
           " bytes";
    return false;
  }
  std::stable_sort(out->candidates.begin(), out->candidates.end(), better);
  out->best = out->candidates.front();
  return true;
}

bool tile_graph(const Graph& g, const TilingOptions& opt, TilingPlan* out, std::string* err) {
  *out = TilingPlan{};
  out->l1_budget = opt.l1_budget;
  out->cores = opt.cores;
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    NodeTiling nt;
    if (!enumerate_tilings(g, int(n), opt, &nt, err)) return false;
    out->nodes.push_back(std::move(nt));
  }
  if (opt.measure_k <= 0) return true;
  if (!opt.measurer) {
    *err = "internal: --measure needs a measurer (the emulator)";
    return false;
  }
  // Run k: every node with its k-th candidate (its last one when it has fewer).
  size_t most = 0;
  for (const NodeTiling& n : out->nodes) most = std::max(most, n.candidates.size());
  const size_t runs = std::min(most, size_t(opt.measure_k));
  for (size_t k = 0; k < runs; ++k) {
    TilingPlan trial = *out;
    for (NodeTiling& n : trial.nodes) n.best = n.candidates[std::min(k, n.candidates.size() - 1)];
    std::vector<double> cyc;
    std::string why;
    if (!opt.measurer->measure(g, trial, &cyc, &why)) {
      *err = why;
      return false;
    }
    if (cyc.empty()) {
      out->notes.push_back("--measure run " + std::to_string(k + 1) + " (candidate " +
                           std::to_string(k + 1) + " of every node) skipped: " + why);
      continue;
    }
    if (cyc.size() != out->nodes.size()) {
      *err = "internal: the measurer returned " + std::to_string(cyc.size()) + " node cycles";
      return false;
    }
    for (size_t i = 0; i < out->nodes.size(); ++i)
      if (k < out->nodes[i].candidates.size()) out->nodes[i].candidates[k].measured = cyc[i];
  }
  for (NodeTiling& n : out->nodes) {
    const size_t k = std::min(n.candidates.size(), runs);
    // A candidate of a skipped run is not known to run at all: the measured ones go first.
    std::stable_sort(n.candidates.begin(), n.candidates.begin() + long(k),
                     [](const Tiling& a, const Tiling& b) {
                       if ((a.measured >= 0) != (b.measured >= 0)) return a.measured >= 0;
                       return better(a, b);
                     });
    n.best = n.candidates.front();
  }
  return true;
}

namespace {
std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace

std::string describe(const Graph& g, const TilingPlan& p, bool candidates) {
  std::string s;
  s += "tiling: " + std::to_string(p.cores) + " cores, L1 budget " + std::to_string(p.l1_budget) +
       " bytes\n";
  s += "node  name                 kernel    tiling                                          L1 "
       "bytes  predicted cycles\n";
  for (size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeTiling& n = p.nodes[i];
    char line[256];
    std::snprintf(line, sizeof line, "%-5zu %-20s %-9s %-47s %8lld %17.0f\n", i,
                  g.nodes[i].name.c_str(), to_string(n.nk.kind), n.best.label().c_str(),
                  static_cast<long long>(n.best.l1_bytes), n.best.cost.total());
    s += line;
  }
  s += "total predicted cycles: " + fmt("%.0f", p.predicted_cycles()) +
       ", L1 peak: " + std::to_string(p.l1_peak()) + " bytes\n";
  for (size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeTiling& n = p.nodes[i];
    s += "\nnode " + std::to_string(i) + " '" + g.nodes[i].name + "': " + n.best.label() + "\n";
    s += "  cycles: compute " + fmt("%.0f", n.best.cost.compute) + ", DMA exposed " +
         fmt("%.0f", n.best.cost.dma_exposed) + ", fixed " + fmt("%.0f", n.best.cost.fixed);
    if (n.best.measured >= 0) s += ", measured " + fmt("%.0f", n.best.measured);
    s += "\n";
    for (const L1Buffer& b : n.best.buffers)
      s += "  L1 " + b.name + ": " + std::to_string(b.bytes) + " x " + std::to_string(b.copies) +
           " at " + std::to_string(b.offset) + " (" + b.what + ")\n";
    s += "  candidates: " + std::to_string(n.considered) + " considered, " +
         std::to_string(n.candidates.size()) + " fit\n";
    if (candidates)
      for (const Tiling& t : n.candidates) {
        char line[256];
        std::snprintf(line, sizeof line, "    %-47s %8lld bytes %12.0f cycles%s\n",
                      t.label().c_str(), static_cast<long long>(t.l1_bytes), t.cost.total(),
                      t.measured >= 0 ? fmt("  measured %.0f", t.measured).c_str() : "");
        s += line;
      }
  }
  for (const std::string& n : p.notes) s += "note: " + n + "\n";
  return s;
}

}  // namespace at
