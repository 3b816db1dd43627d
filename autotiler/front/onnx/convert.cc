#include "front/onnx/convert.h"

#include <algorithm>
#include <map>
#include <set>

#include "front/onnx/fold.h"
#include "front/onnx/onnx_ops.h"

namespace at::onnx_in {
namespace {

std::string supported_list() {
  std::string s;
  for (const OnnxOp& o : onnx_ops()) s += (s.empty() ? "" : ", ") + std::string(o.type);
  return s;
}

// Gives every graph output its ONNX name: the layer that computes it is renamed, or, when
// the tensor is the input or another output, a copy (a slice of every channel) is added.
void name_outputs(const ConvertState& s, const std::vector<std::string>& names, Layers* ls) {
  std::set<std::string> taken(names.begin(), names.end());
  std::map<std::string, std::string> renamed;
  for (const std::string& o : names) {
    const std::string& r = s.resolve(o);
    if (r == o) continue;
    auto producer = std::find_if(ls->layers.begin(), ls->layers.end(),
                                 [&](const Layer& l) { return l.output == r; });
    if (producer != ls->layers.end() && !taken.count(r)) {
      for (Layer& l : ls->layers) {
        if (l.output == r) l.output = o;
        for (std::string& in : l.inputs)
          if (in == r) in = o;
      }
      taken.insert(r);  // the old name is gone; a second output of it needs a copy
      renamed[r] = o;
      ls->shapes.emplace_back(o, s.vals.at(o).dims);
      continue;
    }
    Layer copy;
    copy.kind = LayerKind::kSlice;
    copy.inputs = {renamed.count(r) ? renamed[r] : r};
    copy.output = o;
    copy.begin = 0;
    copy.end = int(to_chw(s.vals.at(o).dims).c);
    copy.src.name = o;
    copy.src.op_type = "Identity";
    ls->layers.push_back(copy);
    ls->shapes.emplace_back(o, s.vals.at(o).dims);
  }
}

}  // namespace

bool convert(const Net& net, Layers* out, OnnxDiag* d) {
  ConvertState s;
  for (const auto& [name, v] : net.initializers) s.vals[name] = Val{v.dims, v};
  s.vals[net.input] = Val{net.input_dims, {}};
  const onnx::GraphProto& g = net.graph();
  for (int i : net.order) {
    const onnx::NodeProto& n = g.node(i);
    const NodeRef ref = net.ref(i);
    const OnnxOp* op = find_onnx_op(n.op_type());
    if (!op)
      return d->node_error(ref, "op type " + quoted(n.op_type()) +
                                    " is not supported (the importer supports " + supported_list() +
                                    ")");
    OpCtx c(n, ref, &s, d);
    if (!op->convert(c) || !c.finish()) return false;
    for (const std::string& o : n.output())
      if (!o.empty() && !s.vals.count(o))
        return d->node_error(ref, "output " + quoted(o) + " is not produced by the conversion");
  }
  Layers& ls = *out;
  ls = Layers{};
  ls.input = net.input;
  ls.input_dims = net.input_dims;
  ls.layers = std::move(s.out.layers);
  for (const onnx::ValueInfoProto& vi : g.output()) {
    const Val& v = s.vals.at(vi.name());
    if (v.constant)
      return d->value_error("output", vi.name(),
                            "is a constant (it does not depend on the input); not supported");
    // A shape the model declares must be the one inferred here.
    if (!vi.type().tensor_type().has_shape()) continue;
    Dims declared;
    bool fixed = true;
    for (const onnx::TensorShapeProto::Dimension& dim : vi.type().tensor_type().shape().dim()) {
      fixed = fixed && dim.has_dim_value();
      declared.push_back(dim.dim_value());
    }
    if (fixed && declared != v.dims)
      return d->value_error("output", vi.name(),
                            "the model declares shape " + dims_str(declared) +
                                ", the importer infers " + dims_str(v.dims));
  }
  ls.outputs.clear();
  for (const std::string& o : net.outputs) ls.outputs.push_back(s.resolve(o));
  std::set<std::string> seen;
  ls.shapes.emplace_back(ls.input, ls.input_dims);
  seen.insert(ls.input);
  for (const Layer& l : ls.layers)
    if (seen.insert(l.output).second) ls.shapes.emplace_back(l.output, s.vals.at(l.output).dims);
  if (!fold_layers(&ls, d)) return false;
  // Folding keeps the resolved names; now the model's output names.
  name_outputs(s, net.outputs, &ls);
  ls.outputs = net.outputs;
  drop_dead_layers(&ls);
  return true;
}

}  // namespace at::onnx_in
