// The parser and verifier on good graphs: what ends up in the IR, defaults, 'extends', modes;
// and robustness: hostile YAML never throws or crashes.
#include <gtest/gtest.h>

#include "front/diag.h"
#include "front/parse.h"

namespace at {
namespace {

const std::string kGraphs = AT_GRAPHS_DIR;

Graph parse(const std::string& text) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_text(text, "t.yaml", &g, &err)) << err;
  return g;
}

TEST(Parse, DronetIr) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(kGraphs + "/dronet.yaml", &g, &err)) << err;
  EXPECT_EQ(g.name, "dronet");
  EXPECT_EQ(g.input.tensor, "image");
  EXPECT_EQ(g.input.frame_w, 324);
  EXPECT_EQ(g.input.frame_h, 244);
  EXPECT_EQ(g.input.crop_x, 62);
  EXPECT_EQ(g.input.crop_y, 44);
  ASSERT_EQ(g.tensors.size(), 19u);  // the input, then one per node in node order
  EXPECT_EQ(g.tensors[0].name, "image");
  EXPECT_EQ(g.tensors[0].frac, 8);
  for (size_t i = 0; i < g.nodes.size(); ++i) EXPECT_EQ(g.tensors[i + 1].name, g.nodes[i].output);
  const Node& c1 = g.nodes[0];
  ASSERT_EQ(c1.ops.size(), 3u);
  EXPECT_EQ(c1.ops[0].kind, OpKind::kSetBias);
  EXPECT_EQ(c1.ops[0].stage, Stage::kPrologue);
  EXPECT_EQ(c1.ops[1].kind, OpKind::kConv);
  EXPECT_EQ(c1.ops[1].kh, 5);
  EXPECT_EQ(c1.ops[1].sh, 2);
  EXPECT_EQ(c1.ops[1].pad_top, 2);
  EXPECT_EQ(c1.ops[2].kind, OpKind::kMaxPool);
  EXPECT_EQ(c1.ops[2].stage, Stage::kEpilogue);
  EXPECT_EQ(c1.ops[2].sh, 2);
  EXPECT_EQ(c1.weights->count, 800);
  EXPECT_EQ(c1.weights->frac, 12);
  EXPECT_EQ(c1.weights->src.file, "weights_conv2d_1.hex");
  EXPECT_TRUE(c1.weights->src.has_sum);
  EXPECT_EQ(c1.weights->src.sum, 25985189u);
  EXPECT_EQ(c1.bias->count, 32);
  EXPECT_EQ(c1.loc.line, 17);
  EXPECT_EQ(c1.mode, Mode::kPerInputChannel);
  const std::vector<int> shifts = {9, 0, 14, 14, 7, 0, 0, 14, 14, 14, 0, 0, 14, 14, 12, 0, 11, 11};
  for (size_t i = 0; i < shifts.size(); ++i) EXPECT_EQ(g.nodes[i].shift, shifts[i]) << i;
  EXPECT_EQ(g.nodes[5].inputs, (std::vector<std::string>{"conv3", "conv4"}));
  EXPECT_EQ(g.producer("conv4"), 4);
  EXPECT_EQ(g.producer("image"), -1);
  EXPECT_EQ(g.tensor("steering")->shape, (Shape{1, 1, 1}));
}

TEST(Parse, ExtendsOverridesModeAndParameters) {
  Graph base, i32, syn;
  std::string err;
  ASSERT_TRUE(parse_graph_file(kGraphs + "/dronet.yaml", &base, &err)) << err;
  ASSERT_TRUE(parse_graph_file(kGraphs + "/dronet_int32.yaml", &i32, &err)) << err;
  ASSERT_TRUE(parse_graph_file(kGraphs + "/dronet_synthetic.yaml", &syn, &err)) << err;
  EXPECT_EQ(i32.name, "dronet_int32");
  EXPECT_EQ(syn.name, "dronet_synthetic");
  ASSERT_EQ(i32.nodes.size(), base.nodes.size());
  for (size_t i = 0; i < base.nodes.size(); ++i) {
    const bool acc = base.nodes[i].has(OpKind::kConv) || base.nodes[i].has(OpKind::kLinear);
    EXPECT_EQ(i32.nodes[i].mode, acc ? Mode::kInt32 : Mode::kPerInputChannel);
    if (syn.nodes[i].weights) {
      EXPECT_EQ(syn.nodes[i].weights->src.kind, ParamSource::Kind::kSynthetic);
      EXPECT_EQ(syn.nodes[i].weights->src.seed, 1 + 2 * i);
      EXPECT_FALSE(syn.nodes[i].weights->src.has_sum);
      EXPECT_EQ(syn.nodes[i].weights->count, base.nodes[i].weights->count);
    }
    if (syn.nodes[i].bias) {
      EXPECT_EQ(syn.nodes[i].bias->src.seed, 2 + 2 * i);
    }
  }
  const Graph w = with_mode(base, Mode::kInt32);
  for (size_t i = 0; i < base.nodes.size(); ++i) EXPECT_EQ(w.nodes[i].mode, i32.nodes[i].mode);
}

TEST(Parse, DefaultsAndShorthands) {
  const Graph g = parse(R"(name: t
mode: int32
input: {name: x, shape: [3, 9, 9], frac: 7}
nodes:
  - {name: p, inputs: [x], output: p, body: [max_pool: {k: 3}]}
  - name: c
    inputs: [p]
    output: c
    body: [conv: {k: 3, out: 2}]
    weights: {synthetic: {seed: 4}, frac: 3}
    mode: per_input_channel
  - name: d
    inputs: [p]
    output: {name: d, frac: 5}
    body: [conv: {k: 1, out: 1}]
    weights: {synthetic: {seed: 4}, frac: 3}
)");
  EXPECT_EQ(g.nodes[0].ops[0].sh, 3);                 // a pool's stride defaults to its window
  EXPECT_EQ(g.tensor("p")->shape, (Shape{3, 3, 3}));  // (9 - 3) / 3 + 1
  EXPECT_EQ(g.tensor("p")->frac, 7);                  // frac defaults to the input's
  EXPECT_EQ(g.nodes[1].ops[0].sh, 1);
  EXPECT_EQ(g.nodes[1].ops[0].pad_top, 0);
  EXPECT_EQ(g.tensor("c")->shape, (Shape{2, 1, 1}));
  EXPECT_EQ(g.nodes[1].shift, 3);  // 3 + 7 - 7
  EXPECT_EQ(g.nodes[1].mode, Mode::kPerInputChannel);
  EXPECT_EQ(g.nodes[2].mode, Mode::kInt32);  // the graph's default
  EXPECT_EQ(g.nodes[2].shift, 5);            // 3 + 7 - 5
  EXPECT_EQ(g.nodes[1].weights->src.lo, -256);
  EXPECT_EQ(g.nodes[1].weights->src.hi, 255);
  // Outputs default to the tensors no node reads, in node order.
  EXPECT_EQ(g.outputs, (std::vector<std::string>{"c", "d"}));
}

TEST(Parse, HostileYamlNeverThrows) {
  const char* inputs[] = {
      "",
      "\t",
      "[[[[[[[[",
      "{a: [}",
      "a: &x [*x]",
      "&a [*a, *a]",
      "name: !!binary AAAA\n",
      "? [a, b]\n: c\n",
      "name: t\ninput: {name: x, shape: [1, 1, 1], frac: 0}\nnodes: [[]]\n",
      "name: t\ninput: {name: x, shape: [1, 1, 1], frac: 0}\nnodes:\n  - {name: [a], inputs: "
      "[x]}\n",
      "name: t\ninput: {name: x, shape: [1, 1, 1], frac: 0}\nnodes:\n  - {name: a, inputs: [x], "
      "output: y, body: [{conv: {k: 1, out: 1}, relu: ~}]}\n",
      "name: t\ninput: {name: x, shape: [1, 1, 1], frac: 0}\nnodes:\n  - {name: a, inputs: [[x]], "
      "output: y, body: [relu]}\n",
      "\xff\xfe\x00",
      "---\n...\n---\n",
  };
  for (const char* text : inputs) {
    Graph g;
    std::string err;
    EXPECT_FALSE(parse_graph_text(text, "t.yaml", &g, &err)) << text;
    EXPECT_EQ(err.rfind("t.yaml", 0), 0u) << err;
  }
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "[";
  Graph g;
  std::string err;
  EXPECT_FALSE(parse_graph_text(deep, "t.yaml", &g, &err));
  EXPECT_EQ(err.substr(0, 40), "t.yaml:1:1: error: nesting too deep (mor");
  std::string dashes;
  for (int i = 0; i < 1000; ++i) dashes += "- ";
  EXPECT_FALSE(parse_graph_text(dashes, "t.yaml", &g, &err));
  EXPECT_EQ(err.substr(0, 40), "t.yaml:1:1: error: nesting too deep (mor");
  // Quotes and comments do not hide brackets from the guard.
  std::string quoted = "name: it's\nx: '";
  for (int i = 0; i < 100000; ++i) quoted += "[";
  EXPECT_FALSE(parse_graph_text(quoted, "t.yaml", &g, &err));
  EXPECT_EQ(err.substr(0, 40), "t.yaml:2:1: error: nesting too deep (mor");
  std::string indented;
  for (int i = 0; i < 2000; ++i) indented += std::string(size_t(i), ' ') + "k:\n";
  EXPECT_FALSE(parse_graph_text(indented, "t.yaml", &g, &err));
  EXPECT_EQ(err.substr(0, 42), "t.yaml:258:1: error: nesting too deep (mor");
}

TEST(Parse, MissingFileAndDirectory) {
  Graph g;
  std::string err;
  EXPECT_FALSE(parse_graph_file(kGraphs + "/no_such.yaml", &g, &err));
  EXPECT_EQ(err, kGraphs + "/no_such.yaml: error: cannot read the graph file: no such file\n");
  EXPECT_FALSE(parse_graph_file(kGraphs, &g, &err));
  EXPECT_EQ(err, kGraphs + ": error: cannot read the graph file: not a regular file\n");
}

TEST(Diag, CaretFollowsTabs) {
  Loc l{"f.yaml", 2, 4};
  EXPECT_EQ(format_diag(l, "bad", "\tab c"), "f.yaml:2:4: error: bad\n\tab c\n\t  ^\n");
  EXPECT_EQ(format_diag(Loc{"f.yaml", 0, 0}, "bad", ""), "f.yaml: error: bad\n");
}

}  // namespace
}  // namespace at
