#include "front/verify.h"

#include <algorithm>
#include <climits>
#include <set>

#include "front/size_checks.h"
#include "ops/op.h"

namespace at::front {
namespace {

std::string q(const std::string& s) {
  return "'" + s + "'";
}
std::string num(int64_t v) {
  return std::to_string(v);
}

// "a 'relu'", "an 'add'".
std::string a_kind(OpKind k) {
  const std::string n = to_string(k);
  return (std::string("aeiou").find(n[0]) != std::string::npos ? "an '" : "a '") + n + "'";
}

bool in_list(const std::vector<OpKind>& v, OpKind k) {
  return std::find(v.begin(), v.end(), k) != v.end();
}

// "a", "a and b", "a, b and c".
std::string join_and(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + v[i];
  return s;
}

// The ops some body takes in a prologue (or an epilogue), in the order the bodies list them.
std::string fusable(bool prologue) {
  std::vector<std::string> names;
  for (const OpDef* b : op_table())
    for (OpKind k : prologue ? b->prologues : b->epilogues)
      if (std::find(names.begin(), names.end(), to_string(k)) == names.end())
        names.push_back(to_string(k));
  return join_and(names);
}

// The bodies that take op k in their prologue.
std::string takers(OpKind k) {
  std::vector<std::string> names;
  for (const OpDef* b : op_table())
    if (in_list(b->prologues, k)) names.push_back(to_string(b->kind));
  return join_and(names);
}

// "conv takes relu and max_pool, max_pool and add take relu": the bodies grouped by the
// epilogues they take.
std::string epilogue_rules() {
  std::vector<std::pair<std::vector<OpKind>, std::vector<std::string>>> groups;
  for (const OpDef* b : op_table()) {
    if (b->epilogues.empty()) continue;
    size_t g = 0;
    while (g < groups.size() && groups[g].first != b->epilogues) ++g;
    if (g == groups.size()) groups.push_back({b->epilogues, {}});
    groups[g].second.push_back(to_string(b->kind));
  }
  std::string s;
  for (const auto& [eps, bodies] : groups) {
    std::vector<std::string> names;
    for (OpKind k : eps) names.push_back(to_string(k));
    s += (s.empty() ? "" : ", ") + join_and(bodies) + (bodies.size() > 1 ? " take " : " takes ") +
         join_and(names);
  }
  return s;
}

// The body op and the checks of a node's composition: which ops may appear in which stage.
bool check_composition(const Node& n, const NodeSource& ns, Diag* d, const Op** body_out) {
  const Op* body = nullptr;
  for (const Op& op : n.ops) {
    const std::string name = q(to_string(op.kind));
    const unsigned stages = op_def(op.kind).stages;
    if (stages == kInPrologue && op.stage != Stage::kPrologue)
      return d->error(op.loc, std::string(to_string(op.kind)) + " belongs in the prologue");
    if (op.stage == Stage::kPrologue && !(stages & kInPrologue))
      return d->error(op.loc, name + " cannot be in the prologue (only " + fusable(true) + " can)");
    if (op.stage == Stage::kBody) {
      if (body) return d->error(op.loc, "a node has one body op; " + name + " is a second one");
      body = &op;
    }
    if (op.stage == Stage::kEpilogue && !(op_def(op.kind).stages & kInEpilogue))
      return d->error(op.loc,
                      name + " cannot be in the epilogue (only " + fusable(false) + " can)");
  }
  if (!body) return d->error(ns.body_loc, "'body' needs one op");
  const std::string bname = q(to_string(body->kind));
  const OpDef& bdef = op_def(body->kind);
  std::vector<OpKind> seen;
  for (const Op& op : n.ops) {
    const std::string oname = to_string(op.kind);
    if (op.stage == Stage::kPrologue) {
      if (!in_list(bdef.prologues, op.kind))
        return d->error(op.loc, oname + " only goes with " + takers(op.kind) + " (" + bname +
                                    " has no prologue)");
      if (&op != &n.ops.front()) return d->error(op.loc, oname + " appears twice");
    }
    if (op.stage != Stage::kEpilogue) continue;
    if (in_list(seen, op.kind)) return d->error(op.loc, oname + " appears twice in the epilogue");
    seen.push_back(op.kind);
    if (!in_list(bdef.epilogues, op.kind))
      return d->error(op.loc, q(to_string(op.kind)) + " cannot follow " + bname +
                                  " (epilogues: " + epilogue_rules() + ")");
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
    if (std::string(what) == "bias")
      for (OpKind k : op_def(kind).prologues)
        if (op_def(k).own_bias)
          return d->error(key_loc,
                          "a bias needs " + std::string(to_string(k)) + " in the prologue");
    return d->error(key_loc, a_kind(kind) + " node takes no " + what);
  }
  return true;
}

bool is8(DType t) {
  return t == DType::kInt8 || t == DType::kUint8;
}

// A node computes in one arithmetic: fixed16, float32 or 8-bit (int8 and uint8 mix). Its
// output takes the first input's dtype unless it gives one; 8-bit tensors have a scale (the
// input's unless given); fixed16 has fracs, the others none.
bool check_types(Node& n, const NodeSource& ns, const std::vector<const Tensor*>& ins, bool accum,
                 Diag* d, Tensor* out) {
  const Tensor& in = *ins[0];
  out->dtype = ns.output_dtype_given ? ns.output_dtype : in.dtype;
  auto family = [](DType t) { return is8(t) ? DType::kInt8 : t; };
  const std::string arith = is8(out->dtype) ? "8-bit" : to_string(out->dtype);
  if (out->dtype == DType::kInt32)
    return d->error(ns.output_dtype_loc, "a tensor cannot be int32 (only parameters can)");
  for (size_t k = 0; k < ins.size(); ++k)
    if (family(ins[k]->dtype) != family(out->dtype))
      return d->error(ns.output_dtype_given && k == 0 ? ns.output_dtype_loc : ns.input_locs[k],
                      "type mismatch: node " + q(n.name) + " computes in " + arith +
                          " but its input " + q(ins[k]->name) + " is " + to_string(ins[k]->dtype));
  if (out->dtype != DType::kFixed16 && ns.output_frac_given)
    return d->error(ns.output_frac_loc, "'frac' is for fixed16 tensors; " + q(out->name) + " is " +
                                            to_string(out->dtype));
  if (is8(out->dtype)) {
    out->scale = ns.output_scale_given ? ns.output_scale : in.scale;
  } else if (ns.output_scale_given) {
    return d->error(ns.output_scale_loc, "'scale' is for int8 and uint8 tensors; " + q(out->name) +
                                             " is " + to_string(out->dtype));
  }
  const bool q8 = is8(out->dtype);
  const DType want_w = q8 ? DType::kInt8 : out->dtype;
  const DType want_b = q8 ? DType::kInt32 : out->dtype;
  if (accum && n.weights && n.weights->dtype != want_w)
    return d->error(n.weights->src.loc, "the weights of a " + arith + " node must be " +
                                            to_string(want_w) + ", not " +
                                            to_string(n.weights->dtype));
  if (n.bias && n.bias->dtype != want_b)
    return d->error(n.bias->src.loc, "the bias of a " + arith + " node must be " +
                                         to_string(want_b) + ", not " + to_string(n.bias->dtype));
  if (q8 && n.weights && !n.weights->scale.empty() && n.weights->scale.size() != 1 &&
      int64_t(n.weights->scale.size()) != out->shape.c)
    return d->error(n.weights->src.loc,
                    "the weights have " + num(int64_t(n.weights->scale.size())) +
                        " scales; give one, or one per output channel (" + num(out->shape.c) + ")");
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
  if (!check_bytes(d, input.loc, "the input " + q(input.name), sat_elems(input.shape),
                   to_string(input.shape)))
    return false;

  for (size_t i = 0; i < g->nodes.size(); ++i) {
    Node& n = g->nodes[i];
    const NodeSource& ns = src.nodes[i];
    const Op* body = nullptr;
    if (!check_composition(n, ns, d, &body)) return false;
    const OpKind kind = body->kind;
    const OpDef& def = op_def(kind);

    // Edges: every input is the graph input or an earlier node's output.
    const size_t want_inputs = size_t(def.inputs);
    if (want_inputs == 0 && n.inputs.size() < 2)
      return d->error(ns.input_locs[0], a_kind(kind) + " node takes two or more inputs, not " +
                                            num(int64_t(n.inputs.size())));
    if (want_inputs != 0 && n.inputs.size() != want_inputs)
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
    const bool accum = def.has_weights;
    if (!check_param(n.weights, ns.weights_key_loc, accum, "weights", kind, d)) return false;
    bool bias_ok = false;
    for (const Op& op : n.ops) bias_ok = bias_ok || op_def(op.kind).own_bias;
    if (!check_param(n.bias, ns.bias_key_loc, bias_ok, "bias", kind, d)) return false;
    if (accum && !n.weights) return d->error(n.loc, "node " + q(n.name) + " needs 'weights'");
    for (const Op& op : n.ops)
      if (op_def(op.kind).needs_bias && !n.bias)
        return d->error(op.loc, std::string(to_string(op.kind)) + " needs a 'bias' in the node");

    // Shapes, op by op.
    Shape s = in.shape;
    ShapeCtx sc{n, ns, ins, d};
    for (const Op& op : n.ops)
      if (!op_def(op.kind).infer(op, sc, &s)) return false;
    if (n.bias) n.bias->count = s.c;

    // Element types: the inputs' and the parameters' match the output's.
    Tensor out;
    out.name = n.output;
    out.shape = s;
    out.loc = ns.output_loc;
    if (!check_types(n, ns, ins, accum, d, &out)) return false;

    // Fractional bits and the shift.
    out.frac = ns.output_frac_given ? ns.output_frac : in.frac;
    if (out.dtype != DType::kFixed16) {
      n.shift = 0;
    } else if (accum) {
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
    } else if (out.frac != in.frac && !def.free_frac) {
      return d->error(ns.output_frac_loc, a_kind(kind) + " node does not rescale: output frac " +
                                              num(out.frac) + " must equal the input frac " +
                                              num(in.frac));
    } else {
      n.shift = 0;
    }
    if (!check_bytes(d, ns.output_loc, "tensor " + q(out.name), sat_elems(s), to_string(s)))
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
