// autotiler info GRAPH [--json]: the layer table of a graph.
#include <ostream>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/json.h"
#include "front/stats.h"
#include "ops/op.h"

namespace at::cli {
namespace {

void shape_json(Json& j, const std::string& k, const Shape& s) {
  j.key(k);
  j.begin_array();
  j.value(s.c);
  j.value(s.h);
  j.value(s.w);
  j.end_array();
}

bool accumulates(const Node& n) {
  const OpDef* d = body_def(n);
  return d && d->has_weights;
}

void print_json(const Graph& g, std::ostream& out) {
  Json j(out);
  j.begin_object();
  j.field("graph", g.name);
  const Tensor& in = *g.tensor(g.input.tensor);
  j.key("input");
  j.begin_object();
  j.field("name", in.name);
  shape_json(j, "shape", in.shape);
  j.field("frac", in.frac);
  if (g.input.frame_w) {
    j.key("frame");
    j.begin_object();
    j.field("width", g.input.frame_w);
    j.field("height", g.input.frame_h);
    j.field("x", g.input.crop_x);
    j.field("y", g.input.crop_y);
    j.end_object();
  }
  j.end_object();
  j.key("layers");
  j.begin_array();
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeStats s = node_stats(g, n);
    j.begin_object();
    j.field("id", int64_t(i));
    j.field("name", n.name);
    j.field("op", describe(n));
    j.key("inputs");
    j.begin_array();
    for (const std::string& t : n.inputs) j.value(t);
    j.end_array();
    j.field("output", n.output);
    shape_json(j, "in", s.in);
    shape_json(j, "out", s.out);
    j.field("frac", g.tensor(n.output)->frac);
    if (accumulates(n)) {
      j.field("shift", n.shift);
      j.field("mode", to_string(n.mode));
    }
    j.field("macs", s.macs);
    j.field("params", s.params);
    j.field("weight_bytes", s.weight_bytes);
    j.field("out_bytes", s.out_bytes);
    j.end_object();
  }
  j.end_array();
  const GraphStats t = graph_stats(g);
  j.key("totals");
  j.begin_object();
  j.field("conv_macs", t.conv_macs);
  j.field("macs", t.macs);
  j.field("params", t.params);
  j.field("weight_bytes", t.weight_bytes);
  j.field("out_bytes", t.out_bytes);
  j.end_object();
  j.key("outputs");
  j.begin_array();
  for (const std::string& o : g.outputs) j.value(o);
  j.end_array();
  j.end_object();
}

void print_text(const Graph& g, std::ostream& out) {
  const Tensor& in = *g.tensor(g.input.tensor);
  out << "graph " << g.name << ": " << g.nodes.size() << " nodes; input " << in.name << " "
      << to_string(in.shape) << " Q" << in.frac;
  if (g.input.frame_w)
    out << ", cropped at (" << g.input.crop_x << ", " << g.input.crop_y << ") from a "
        << g.input.frame_w << "x" << g.input.frame_h << " frame";
  out << "\n\n";
  Table t({"id", "name", "op", "in", "out", "Q", "shift", "mode", "MACs", "params", "weight B",
           "out B"});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    const NodeStats s = node_stats(g, n);
    const bool acc = accumulates(n);
    t.row({std::to_string(i), n.name, describe(n), to_string(s.in), to_string(s.out),
           std::to_string(g.tensor(n.output)->frac), acc ? std::to_string(n.shift) : "",
           acc ? to_string(n.mode) : "", grouped(s.macs), grouped(s.params),
           grouped(s.weight_bytes), grouped(s.out_bytes)});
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
