// autotiler info GRAPH [--json]: the layer table of a graph.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "codegen/c_writer.h"
#include "front/stats.h"
#include "json/json.h"
#include "ops/op.h"

namespace at::cli {
namespace {

json::Value shape_json(const Shape& s) {
  return {s.c, s.h, s.w};
}

bool accumulates(const Node& n) {
  const OpDef* d = body_def(n);
  return d && d->has_weights;
}

// The Q column: a fixed16 tensor's frac, else its type (with an 8-bit tensor's scale).
std::string format_of(const Tensor& t) {
  if (t.dtype == DType::kFixed16) return std::to_string(t.frac);
  if (t.dtype == DType::kFloat32) return "f32";
  return std::string(t.dtype == DType::kInt8 ? "i8" : "u8") + " " + strf("%.4g", double(t.scale));
}

void print_json(const Graph& g, std::ostream& out) {
  json::Value j;
  j["graph"] = g.name;
  const Tensor& in = *g.tensor(g.input.tensor);
  json::Value& ji = j["input"];
  ji["name"] = in.name;
  ji["shape"] = shape_json(in.shape);
  if (in.dtype == DType::kFixed16)
    ji["frac"] = in.frac;
  else
    ji["dtype"] = to_string(in.dtype);
  if (g.input.frame_w)
    ji["frame"] = {{"width", g.input.frame_w},
                   {"height", g.input.frame_h},
                   {"x", g.input.crop_x},
                   {"y", g.input.crop_y}};
  json::Value& layers = j["layers"] = json::Value::array();
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeStats s = node_stats(g, n);
    json::Value& l = layers.emplace_back();
    l["id"] = i;
    l["name"] = n.name;
    l["op"] = describe(n);
    l["inputs"] = n.inputs;
    l["output"] = n.output;
    l["in"] = shape_json(s.in);
    l["out"] = shape_json(s.out);
    const Tensor& ot = *g.tensor(n.output);
    if (ot.dtype == DType::kFixed16)
      l["frac"] = ot.frac;
    else
      l["dtype"] = to_string(ot.dtype);
    if (ot.dtype == DType::kInt8 || ot.dtype == DType::kUint8) l["scale"] = ot.scale;
    if (accumulates(n) && ot.dtype == DType::kFixed16) {
      l["shift"] = n.shift;
      l["mode"] = to_string(n.mode);
    }
    l["macs"] = s.macs;
    l["params"] = s.params;
    l["weight_bytes"] = s.weight_bytes;
    l["out_bytes"] = s.out_bytes;
  }
  const GraphStats t = graph_stats(g);
  j["totals"] = {{"conv_macs", t.conv_macs},
                 {"macs", t.macs},
                 {"params", t.params},
                 {"weight_bytes", t.weight_bytes},
                 {"out_bytes", t.out_bytes}};
  j["outputs"] = g.outputs;
  out << json::dump(j, 9);
}

void print_text(const Graph& g, std::ostream& out) {
  const Tensor& in = *g.tensor(g.input.tensor);
  out << "graph " << g.name << ": " << g.nodes.size() << " nodes; input " << in.name << " "
      << to_string(in.shape)
      << (in.dtype == DType::kFixed16 ? " Q" + std::to_string(in.frac) : " " + format_of(in));
  if (g.input.frame_w)
    out << ", cropped at (" << g.input.crop_x << ", " << g.input.crop_y << ") from a "
        << g.input.frame_w << "x" << g.input.frame_h << " frame";
  out << "\n\n";
  Table t({"id", "name", "op", "in", "out", "Q", "shift", "mode", "MACs", "params", "weight B",
           "out B"});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeStats s = node_stats(g, n);
    const Tensor& ot = *g.tensor(n.output);
    const bool acc = accumulates(n) && ot.dtype == DType::kFixed16;
    t.row({std::to_string(i), n.name, describe(n), to_string(s.in), to_string(s.out), format_of(ot),
           acc ? std::to_string(n.shift) : "", acc ? to_string(n.mode) : "", grouped(s.macs),
           grouped(s.params), grouped(s.weight_bytes), grouped(s.out_bytes)});
  }
  const GraphStats s = graph_stats(g);
  t.rule();
  t.row({"", "total", "", "", "", "", "", "", grouped(s.macs), grouped(s.params),
         grouped(s.weight_bytes), grouped(s.out_bytes)});
  t.print(out);
  out << "\nconvolution MACs " << grouped(s.conv_macs) << ", all MACs " << grouped(s.macs)
      << ", parameters " << grouped(s.params) << ", weight bytes " << grouped(s.weight_bytes)
      << "\noutputs:";
  for (const std::string& o : g.outputs) out << " " << o;
  out << "\n";
}

}  // namespace

int cmd_info(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("info",
         "Prints the layer table of a graph: per node kernel its ops, input and output\n"
         "shapes, output Q format, shift and arithmetic mode, MACs, parameters, weight\n"
         "bytes and output bytes; then the totals.");
  std::string graph, mode;
  bool json = false;
  a.positional("GRAPH", "graph file (docs/graph-format.md)", &graph);
  a.option("--mode", "MODE", "override the arithmetic mode: per_input_channel or int32", &mode);
  a.flag("--json", "print JSON instead of the table", &json);
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  Graph g;
  if (int rc = load_graph(graph, mode, &g, err); rc >= 0) return rc;
  if (json)
    print_json(g, out);
  else
    print_text(g, out);
  return 0;
}

}  // namespace at::cli
