#include "codegen/l3_layout.h"

#include "ops/op.h"

namespace at {

void emit_l3_defines(CWriter& w, const NetCtx& c) {
  const Graph& g = c.g;
  w.comment("Where each node's weights and bias are in the L3 image.");
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const NodeKernel& nk = c.tp.nodes[i].nk;
    if (!op_def(nk.kind).has_weights) continue;
    const mem::L3Params& l = c.mp.l3[i];
    w.line(strf("#define N%zu_L3_W %lldu /* %s weights, %lld bytes */", i,
                static_cast<long long>(l.weights_offset),
                comment_text(c_string(g.nodes[i].name)).c_str(),
                static_cast<long long>(l.weights_bytes)));
    if (nk.has_bias)
      w.line(strf("#define N%zu_L3_B %lldu /* %s bias, %lld bytes */", i,
                  static_cast<long long>(l.bias_offset),
                  comment_text(c_string(g.nodes[i].name)).c_str(),
                  static_cast<long long>(l.bias_bytes)));
  }
  w.blank();
}

std::string l3_layout_report(const Graph& g, const mem::MemoryPlan& mp) {
  std::string s = "\n== L3 image (" + std::to_string(mp.l3_size) + " bytes)\n";
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const mem::L3Params& l = mp.l3[i];
    if (l.weights_offset < 0) continue;
    s += strf("  %-12s weights %8lld + %6lld bytes, bias %8lld + %4lld bytes\n",
              g.nodes[i].name.c_str(), static_cast<long long>(l.weights_offset),
              static_cast<long long>(l.weights_bytes), static_cast<long long>(l.bias_offset),
              static_cast<long long>(l.bias_bytes));
  }
  s += strf("  %-12s %8lld bytes at %lld\n", "input",
            static_cast<long long>(mp.l3_size - mp.l3_input_offset),
            static_cast<long long>(mp.l3_input_offset));
  return s;
}

}  // namespace at
