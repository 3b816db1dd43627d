#include "front/onnx/model.h"

#include <set>

#include "host_file.h"

namespace at::onnx_in {
namespace {

bool is_default_domain(const std::string& d) {
  return d.empty() || d == "ai.onnx";
}

// The static shape of a value_info of a float32 tensor; false with the reason otherwise.
bool tensor_shape(const onnx::ValueInfoProto& v, std::vector<int64_t>* dims, std::string* why) {
  if (!v.type().has_tensor_type()) {
    *why = "is not a tensor";
    return false;
  }
  const onnx::TypeProto::Tensor& t = v.type().tensor_type();
  if (t.elem_type() != onnx::TensorProto::FLOAT) {
    *why =
        "has element type " + elem_type_name(t.elem_type()) + "; only FLOAT (float32) is supported";
    return false;
  }
  if (!t.has_shape()) {
    *why = "has no shape";
    return false;
  }
  dims->clear();
  for (const onnx::TensorShapeProto::Dimension& dim : t.shape().dim()) {
    if (!dim.has_dim_value()) {
      *why = "has a symbolic dimension" +
             (dim.dim_param().empty() ? std::string() : " " + quoted(dim.dim_param())) +
             "; the importer needs a fixed shape (batch 1)";
      return false;
    }
    if (dim.dim_value() < 1) {
      *why = "has dimension " + std::to_string(dim.dim_value()) + "; dimensions must be >= 1";
      return false;
    }
    dims->push_back(dim.dim_value());
  }
  if (elem_count(*dims) < 0) {
    *why = "shape " + dims_str(*dims) + " holds more than 2^28 elements";
    return false;
  }
  return true;
}

}  // namespace

NodeRef Net::ref(int node) const {
  const onnx::NodeProto& n = graph().node(node);
  return NodeRef{node, n.name(), n.op_type(), opset};
}

bool read_model(const std::string& path, Net* net, std::string* err) {
  std::vector<uint8_t> bytes;
  std::string why;
  if (!gap8emu::read_input_file(path, kMaxModelBytes, &bytes, &why)) {
    *err = file_error(path, why);
    return false;
  }
  return read_model_bytes(bytes.data(), bytes.size(), path, net, err);
}

bool read_model_bytes(const void* data, size_t size, const std::string& file, Net* net,
                      std::string* err) {
  OnnxDiag d(file);
  net->file = file;
  if (size == 0) {
    d.error("empty file, not an ONNX model");
  } else if (size > kMaxModelBytes) {
    d.error("larger than " + std::to_string(kMaxModelBytes) + " bytes");
  } else if (!net->model.ParseFromArray(data, int(size))) {
    d.error("not an ONNX model (the protobuf does not parse: truncated, or another format)");
  } else {
    check_model(net, &d);
  }
  *err = d.str();
  return d.ok();
}

bool check_model(Net* net, OnnxDiag* d) {
  const onnx::ModelProto& m = net->model;
  if (!m.has_graph() || m.graph().node_size() == 0) {
    return d->error("not an ONNX model: no graph with nodes (ir_version " +
                    std::to_string(m.ir_version()) + ")");
  }
  net->opset = 0;
  for (const onnx::OperatorSetIdProto& o : m.opset_import())
    if (is_default_domain(o.domain())) net->opset = int(std::min<int64_t>(o.version(), 1 << 20));
  if (m.opset_import_size() == 0 && m.ir_version() >= 1 && m.ir_version() <= 2) net->opset = 1;
  if (net->opset < kMinOpset || net->opset > kMaxOpset)
    return d->error("opset " + std::to_string(net->opset) + " of the default domain; opsets " +
                    std::to_string(kMinOpset) + " to " + std::to_string(kMaxOpset) +
                    " are supported");
  const onnx::GraphProto& g = m.graph();
  if (g.sparse_initializer_size() > 0)
    return d->value_error("initializer", g.sparse_initializer(0).values().name(),
                          "sparse initializers are not supported");

  // Initializers.
  net->initializers.clear();
  for (const onnx::TensorProto& t : g.initializer()) {
    if (t.name().empty()) return d->error("an initializer has no name");
    std::string why;
    Dense v;
    if (!from_proto(t, &v, &why)) return d->value_error("initializer", t.name(), why);
    if (!net->initializers.emplace(t.name(), std::move(v)).second)
      return d->value_error("initializer", t.name(), "defined twice");
  }

  // The one graph input.
  net->input.clear();
  std::set<std::string> defined;
  for (const auto& [name, v] : net->initializers) defined.insert(name);
  for (const onnx::ValueInfoProto& v : g.input()) {
    if (net->initializers.count(v.name())) continue;  // a default value, not an input
    if (v.name().empty()) return d->error("a graph input has no name");
    if (!net->input.empty())
      return d->value_error("input", v.name(),
                            "a second graph input (the first is " + quoted(net->input) +
                                "); the importer takes models with one input");
    std::string why;
    if (!tensor_shape(v, &net->input_dims, &why)) return d->value_error("input", v.name(), why);
    if (net->input_dims.size() > 4)
      return d->value_error("input", v.name(),
                            "has rank " + std::to_string(net->input_dims.size()) +
                                "; at most 4 (N, C, H, W) is supported");
    if (net->input_dims.size() == 4 && net->input_dims[0] != 1)
      return d->value_error("input", v.name(),
                            "has batch " + std::to_string(net->input_dims[0]) + " (shape " +
                                dims_str(net->input_dims) + "); batch must be 1");
    net->input = v.name();
    defined.insert(v.name());
  }
  if (net->input.empty()) return d->error("the graph has no input (every input is an initializer)");

  // Nodes: domains, outputs produced once, inputs defined; then a topological order.
  std::map<std::string, int> producer;
  for (int i = 0; i < g.node_size(); ++i) {
    const onnx::NodeProto& n = g.node(i);
    if (!is_default_domain(n.domain()))
      return d->node_error(net->ref(i), "domain " + quoted(n.domain()) +
                                            " is not supported (only the default ONNX domain)");
    if (n.output_size() == 0) return d->node_error(net->ref(i), "the node has no output");
    for (const std::string& o : n.output()) {
      if (o.empty()) continue;  // an optional output left out
      if (defined.count(o))
        return d->node_error(
            net->ref(i), "output " + quoted(o) + " is already the graph input or an initializer");
      if (auto [it, fresh] = producer.emplace(o, i); !fresh)
        return d->node_error(net->ref(i), "output " + quoted(o) + " is also produced by " +
                                              describe(net->ref(it->second)));
    }
  }
  std::vector<int> waiting(size_t(g.node_size()), 0);
  std::vector<std::vector<int>> users(size_t(g.node_size()));
  for (int i = 0; i < g.node_size(); ++i) {
    std::set<int> deps;
    for (const std::string& in : g.node(i).input()) {
      if (in.empty() || defined.count(in)) continue;
      auto it = producer.find(in);
      if (it == producer.end())
        return d->node_error(net->ref(i),
                             "input " + quoted(in) +
                                 " is not defined: no initializer, graph input or node output "
                                 "has this name");
      deps.insert(it->second);
    }
    waiting[size_t(i)] = int(deps.size());
    for (int p : deps) users[size_t(p)].push_back(i);
  }
  // Kahn's algorithm taking the lowest ready index first: a sorted model keeps its order.
  std::set<int> ready;
  for (int i = 0; i < g.node_size(); ++i)
    if (waiting[size_t(i)] == 0) ready.insert(i);
  net->order.clear();
  while (!ready.empty()) {
    const int i = *ready.begin();
    ready.erase(ready.begin());
    net->order.push_back(i);
    for (int u : users[size_t(i)])
      if (--waiting[size_t(u)] == 0) ready.insert(u);
  }
  if (int(net->order.size()) != g.node_size()) {
    // Walk from a waiting node up through waiting producers: the first node met twice lies
    // on a cycle.
    int i = 0;
    while (waiting[size_t(i)] == 0) ++i;
    std::vector<bool> seen(size_t(g.node_size()), false);
    while (!seen[size_t(i)]) {
      seen[size_t(i)] = true;
      for (const std::string& in : g.node(i).input()) {
        auto it = producer.find(in);
        if (it != producer.end() && waiting[size_t(it->second)] > 0) {
          i = it->second;
          break;
        }
      }
    }
    return d->node_error(net->ref(i),
                         "the graph has a cycle through this node (one of its inputs depends on "
                         "its own output)");
  }

  // Outputs.
  net->outputs.clear();
  std::set<std::string> outs;
  if (g.output_size() == 0) return d->error("the graph has no output");
  for (const onnx::ValueInfoProto& v : g.output()) {
    if (!outs.insert(v.name()).second)
      return d->value_error("output", v.name(), "listed twice among the graph outputs");
    if (!producer.count(v.name()) && v.name() != net->input)
      return d->value_error("output", v.name(), "no node produces it");
    if (v.type().has_tensor_type() &&
        v.type().tensor_type().elem_type() != onnx::TensorProto::FLOAT)
      return d->value_error("output", v.name(),
                            "has element type " +
                                elem_type_name(v.type().tensor_type().elem_type()) +
                                "; only FLOAT (float32) is supported");
    net->outputs.push_back(v.name());
  }
  return d->ok();
}

}  // namespace at::onnx_in
