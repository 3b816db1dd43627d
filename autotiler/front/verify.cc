#include "front/verify.h"

#include <climits>
#include <set>

namespace at::front {
namespace {

constexpr int64_t kMaxBytes = 0xFFFFFFFFll;  // a buffer must be addressable with 32 bits

std::string q(const std::string& s) {
  return "'" + s + "'";
}
std::string num(int64_t v) {
  return std::to_string(v);
}

// a * b, saturating at INT64_MAX (operands are non-negative).
int64_t mul(int64_t a, int64_t b) {
  if (a != 0 && b > INT64_MAX / a) return INT64_MAX;
  return a * b;
}
int64_t elems(const Shape& s) {
  return mul(mul(s.c, s.h), s.w);
}

bool check_bytes(Diag* d, const Loc& loc, const std::string& what, int64_t n_elems,
                 const std::string& dims) {
  const int64_t bytes = mul(n_elems, 2);
  if (bytes <= kMaxBytes) return true;
  return d->error(loc, dims + " int16 for " + what + ": " +
                           (bytes == INT64_MAX ? std::string("more than 2^63") : num(bytes)) +
                           " bytes, more than a 32-bit address space holds");
}

// "a 'relu'", "an 'add'".
std::string a_kind(OpKind k) {
  return (k == OpKind::kAdd ? "an '" : "a '") + std::string(to_string(k)) + "'";
}

// The body op and the checks of a node's composition: which ops may appear in which stage.
bool check_composition(const Node& n, const NodeSource& ns, Diag* d, const Op** body_out) {
  const Op* body = nullptr;
  for (const Op& op : n.ops) {
    const std::string name = q(to_string(op.kind));
    if (op.kind == OpKind::kSetBias && op.stage != Stage::kPrologue)
      return d->error(op.loc, "set_bias belongs in the prologue");
    if (op.stage == Stage::kPrologue && op.kind != OpKind::kSetBias)
      return d->error(op.loc, name + " cannot be in the prologue (only set_bias can)");
    if (op.stage == Stage::kBody) {
      if (body) return d->error(op.loc, "a node has one body op; " + name + " is a second one");
      body = &op;
    }
    if (op.stage == Stage::kEpilogue && op.kind != OpKind::kRelu && op.kind != OpKind::kMaxPool)
      return d->error(op.loc, name + " cannot be in the epilogue (only relu and max_pool can)");
  }
  if (!body) return d->error(ns.body_loc, "'body' needs one op");
  const std::string bname = q(to_string(body->kind));
  bool relu = false, pool = false;
  for (const Op& op : n.ops) {
    if (op.stage == Stage::kPrologue) {
      if (body->kind != OpKind::kConv)
        return d->error(op.loc, "set_bias only goes with conv (" + bname + " has no prologue)");
      if (&op != &n.ops.front()) return d->error(op.loc, "set_bias appears twice");
    }
    if (op.stage != Stage::kEpilogue) continue;
    if (op.kind == OpKind::kRelu) {
      if (relu) return d->error(op.loc, "relu appears twice in the epilogue");
      relu = true;
    } else {
      if (pool) return d->error(op.loc, "max_pool appears twice in the epilogue");
      pool = true;
    }
    const bool allowed = body->kind == OpKind::kConv ||
                         (op.kind == OpKind::kRelu &&
                          (body->kind == OpKind::kMaxPool || body->kind == OpKind::kAdd));
    if (!allowed)
      return d->error(op.loc, q(to_string(op.kind)) + " cannot follow " + bname +
                                  " (epilogues: conv takes relu and max_pool, max_pool and add "
                                  "take relu)");
  }
  *body_out = body;
  return true;
}

// Does node j depend, transitively, on node i's output?
bool depends_on(const Graph& g, size_t j, size_t i) {
  std::vector<bool> seen(g.nodes.size(), false);
  std::vector<size_t> todo{j};
  while (!todo.empty()) {
    const size_t k = todo.back();
    todo.pop_back();
    if (k == i) return true;
    if (seen[k]) continue;
    seen[k] = true;
    for (const std::string& in : g.nodes[k].inputs)
      for (size_t p = 0; p < g.nodes.size(); ++p)
        if (g.nodes[p].output == in && !seen[p]) todo.push_back(p);
  }
  return false;
}

bool check_param(const std::optional<Param>& p, const Loc& key_loc, bool wanted, const char* what,
                 OpKind kind, Diag* d) {
  if (p && !wanted) {
    if (std::string(what) == "bias" && kind == OpKind::kConv)
      return d->error(key_loc, "a bias needs set_bias in the prologue");
    return d->error(key_loc, a_kind(kind) + " node takes no " + what);
  }
  return true;
}

}  // namespace

bool verify_graph(Graph* g, const SourceMap& src, Diag* d) {
  // Names first, so errors about edges can say where a name comes from.
  for (size_t i = 0; i < g->nodes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (g->nodes[i].name == g->nodes[j].name)
        return d->error(g->nodes[i].loc, "duplicate node name " + q(g->nodes[i].name) +
                                             " (first at line " + num(g->nodes[j].loc.line) + ")");
  const Tensor& input = g->tensors.front();
  for (size_t i = 0; i < g->nodes.size(); ++i) {
    const std::string& t = g->nodes[i].output;
    const Loc& l = src.nodes[i].output_loc;
    if (t == input.name)
      return d->error(l, "tensor " + q(t) + " is the graph input (line " + num(input.loc.line) +
                             "); a node cannot produce it");
    for (size_t j = 0; j < i; ++j)
      if (g->nodes[j].output == t)
        return d->error(l, "tensor " + q(t) + " is already produced by node " +
                               q(g->nodes[j].name) + " (line " + num(src.nodes[j].output_loc.line) +
                               ")");
  }
  if (!check_bytes(d, input.loc, "the input " + q(input.name), elems(input.shape),
                   to_string(input.shape)))
    return false;

  for (size_t i = 0; i < g->nodes.size(); ++i) {
    Node& n = g->nodes[i];
    const NodeSource& ns = src.nodes[i];
    const Op* body = nullptr;
    if (!check_composition(n, ns, d, &body)) return false;
    const OpKind kind = body->kind;

    // Edges: every input is the graph input or an earlier node's output.
    const size_t want_inputs = kind == OpKind::kAdd ? 2 : 1;
    if (n.inputs.size() != want_inputs)
      return d->error(
          ns.input_locs[n.inputs.size() > want_inputs ? want_inputs : n.inputs.size() - 1],
          a_kind(kind) + " node takes " + num(int64_t(want_inputs)) + " input" +
              (want_inputs > 1 ? "s" : "") + ", not " + num(int64_t(n.inputs.size())));
    std::vector<const Tensor*> ins;
    for (size_t k = 0; k < n.inputs.size(); ++k) {
      const std::string& name = n.inputs[k];
      const Tensor* t = g->tensor(name);  // only tensors of earlier nodes exist yet
      if (!t) {
        const int p = g->producer(name);
        if (p >= 0 && (size_t(p) == i || depends_on(*g, size_t(p), i)))
          return d->error(ns.input_locs[k],
                          "cyclic edge: tensor " + q(name) + " is produced by node " +
                              q(g->nodes[size_t(p)].name) + ", which depends on node " + q(n.name));
        if (p >= 0)
          return d->error(ns.input_locs[k], "tensor " + q(name) + " is produced later, by node " +
                                                q(g->nodes[size_t(p)].name) + " (line " +
                                                num(g->nodes[size_t(p)].loc.line) +
                                                "): nodes must be in dependency order");
        return d->error(ns.input_locs[k], "unknown tensor " + q(name));
      }
      ins.push_back(t);
    }
    const Tensor& in = *ins[0];

    // Parameters: which a node takes.
    const bool accum = kind == OpKind::kConv || kind == OpKind::kLinear;
    if (!check_param(n.weights, ns.weights_key_loc, accum, "weights", kind, d)) return false;
    const bool bias_ok = kind == OpKind::kLinear || n.has(OpKind::kSetBias);
    if (!check_param(n.bias, ns.bias_key_loc, bias_ok, "bias", kind, d)) return false;
    if (accum && !n.weights) return d->error(n.loc, "node " + q(n.name) + " needs 'weights'");
    if (n.has(OpKind::kSetBias) && !n.bias)
      return d->error(n.ops.front().loc, "set_bias needs a 'bias' in the node");

    // Shapes, op by op.
    Shape s = in.shape;
    for (const Op& op : n.ops) {
      if (op.kind == OpKind::kConv) {
        const int64_t ph = int64_t(s.h) + 2 * int64_t(op.pad);
        const int64_t pw = int64_t(s.w) + 2 * int64_t(op.pad);
        if (op.k > ph || op.k > pw)
          return d->error(op.loc, "kernel " + num(op.k) + "x" + num(op.k) +
                                      " is larger than the padded input " + num(ph) + "x" +
                                      num(pw) + " (" + to_string(s) + ", pad " + num(op.pad) + ")");
        const int64_t oh = (ph - op.k) / op.stride + 1, ow = (pw - op.k) / op.stride + 1;
        if (oh > INT32_MAX || ow > INT32_MAX)
          return d->error(op.loc, "the conv output is " + num(oh) + "x" + num(ow) +
                                      ": larger than 32-bit sizes allow");
        const int64_t wcount = mul(mul(mul(ns.cout, s.c), op.k), op.k);
        if (!check_bytes(d, n.weights->src.loc, "the weights", wcount,
                         num(ns.cout) + "x" + num(s.c) + "x" + num(op.k) + "x" + num(op.k)))
          return false;
        n.weights->count = wcount;
        s = Shape{ns.cout, int(oh), int(ow)};
        if (!check_bytes(d, op.loc, "the conv output", elems(s), to_string(s))) return false;
      } else if (op.kind == OpKind::kMaxPool) {
        if (op.k > s.h || op.k > s.w)
          return d->error(op.loc, "pool window " + num(op.k) + "x" + num(op.k) +
                                      " is larger than its input " + to_string(s));
        s = Shape{s.c, (s.h - op.k) / op.stride + 1, (s.w - op.k) / op.stride + 1};
      } else if (op.kind == OpKind::kAdd) {
        const Tensor& b = *ins[1];
        if (b.shape != in.shape)
          return d->error(ns.input_locs[1], "shape mismatch: add of " + q(in.name) + " (" +
                                                to_string(in.shape) + ") and " + q(b.name) + " (" +
                                                to_string(b.shape) + ")");
        if (b.frac != in.frac)
          return d->error(ns.input_locs[1], "frac mismatch: add of " + q(in.name) + " (frac " +
                                                num(in.frac) + ") and " + q(b.name) + " (frac " +
                                                num(b.frac) + ")");
      } else if (op.kind == OpKind::kLinear) {
        const int64_t wcount = mul(ns.cout, elems(s));
        if (!check_bytes(d, n.weights->src.loc, "the weights", wcount,
                         num(ns.cout) + "x" + num(elems(s))))
          return false;
        n.weights->count = wcount;
        s = Shape{ns.cout, 1, 1};
      }
    }
    if (n.bias) n.bias->count = s.c;

    // Fractional bits and the shift.
    Tensor out;
    out.name = n.output;
    out.shape = s;
    out.loc = ns.output_loc;
    out.frac = ns.output_frac_given ? ns.output_frac : in.frac;
    if (accum) {
      const int shift = n.weights->frac + in.frac - out.frac;
      if (shift < 0 || shift > 31)
        return d->error(ns.output_frac_given ? ns.output_frac_loc : ns.weights_frac_loc,
                        "shift = weight frac " + num(n.weights->frac) + " + input frac " +
                            num(in.frac) + " - output frac " + num(out.frac) + " = " + num(shift) +
                            " is outside 0..31");
      n.shift = shift;
      if (n.bias && n.bias->frac != out.frac)
        return d->error(ns.bias_frac_loc, "bias frac " + num(n.bias->frac) +
                                              " must equal the output frac " + num(out.frac));
    } else if (out.frac != in.frac) {
      return d->error(ns.output_frac_loc, a_kind(kind) + " node does not rescale: output frac " +
                                              num(out.frac) + " must equal the input frac " +
                                              num(in.frac));
    } else {
      n.shift = 0;
    }
    if (!check_bytes(d, ns.output_loc, "tensor " + q(out.name), elems(s), to_string(s)))
      return false;
    g->tensors.push_back(out);
  }

  // Network outputs: given, or every tensor that no node reads.
  if (src.outputs_given) {
    if (g->outputs.empty()) return d->error(src.nodes_loc, "'outputs' must not be empty");
    for (size_t k = 0; k < g->outputs.size(); ++k) {
      if (!g->tensor(g->outputs[k]))
        return d->error(src.output_locs[k], "unknown tensor " + q(g->outputs[k]));
      for (size_t j = 0; j < k; ++j)
        if (g->outputs[j] == g->outputs[k])
          return d->error(src.output_locs[k], "output " + q(g->outputs[k]) + " is listed twice");
    }
  } else {
    std::set<std::string> read;
    for (const Node& n : g->nodes) read.insert(n.inputs.begin(), n.inputs.end());
    for (const Node& n : g->nodes)
      if (!read.count(n.output)) g->outputs.push_back(n.output);
  }
  return true;
}

}  // namespace at::front
