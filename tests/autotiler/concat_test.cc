// concat end to end (graphs/examples/inception_concat.yaml): the producers write placed
// inputs into their slices, nested concats share the outer buffer, the network input is
// copied, a concat is a network output; the generated code and the plan report say which
// input went where, and the runs are bit-exact with the reference executor on the host and on
// gap8-emu with every planner, the memory passes, weight streaming and the PMSIS API.
#include <gtest/gtest.h>

#include "codegen/api.h"
#include "flow/compile.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"

namespace at {
namespace {

Graph example() {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/examples/inception_concat.yaml", &g, &err))
      << err;
  return g;
}

// A copy larger than a small L1: the network input goes through L1 in several tiles.
const char* kWideCopy = R"(name: wide_copy
input: {name: x, shape: [6, 20, 20], frac: 9}
nodes:
  - name: pos
    inputs: [x]
    output: r
    body: [relu]
  - name: cat
    inputs: [r, x, r]
    output: cat
    body: [concat]
)";

const std::string* file(const Compiled& c, const std::string& name) {
  for (const GeneratedFile& f : c.files)
    if (f.name == name) return &f.text;
  return nullptr;
}

bool has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

TEST(Concat, GeneratedCodePlacesAndCopies) {
  const Graph g = example();
  CompileOptions o;
  o.source_name = "inception_concat.yaml";
  Compiled c;
  std::string err;
  ASSERT_TRUE(compile_graph(g, o, &c, &err)) << err;
  const std::string* net = file(c, "inception_concat.c");
  const std::string* plan = file(c, "plan.txt");
  ASSERT_TRUE(net && plan);
  // The views: one macro each, the slice of the outermost concat's buffer.
  EXPECT_TRUE(has(*net, "#define INCEPTION_CONCAT_L2_S ")) << *net;
  EXPECT_TRUE(has(*net, "/* \"s\", slice of \"cat2\" at +1280, 1024 bytes */")) << *net;
  EXPECT_TRUE(has(*net, "/* \"cat\", slice of \"cat2\" at +0, 1280 bytes */")) << *net;
  // The branches write into the slices; cat and cat2 run no kernel.
  EXPECT_TRUE(has(*net, "(ctx->l2 + INCEPTION_CONCAT_L2_B3); /* b3, 6x8x8 */")) << *net;
  EXPECT_FALSE(has(*net, "static void node7_cat(")) << *net;
  EXPECT_FALSE(has(*net, "node8_cat2, &ctx")) << *net;
  EXPECT_TRUE(has(*net, "No kernel: the producers write every input into its slice")) << *net;
  EXPECT_TRUE(has(*net, "/* No kernel: the producers wrote the inputs into their slices")) << *net;
  // widen copies the network input only.
  EXPECT_TRUE(
      has(*net,
          "n1_copy(ctx, &l1_in, (const int16_t*)(ctx->l2 + INCEPTION_CONCAT_L2_X), out + 0, "
          "768);"))
      << *net;
  EXPECT_TRUE(has(*net, "input 1 \"xr\" (3x16x16): bytes [1536, 3072) of the output, placed"))
      << *net;
  // The network output is a concat.
  EXPECT_TRUE(has(*net,
                  "inception_concat_output_offsets[INCEPTION_CONCAT_NB_OUTPUTS] = {\n"
                  "  INCEPTION_CONCAT_L2_OUT,"))
      << *net;
  EXPECT_TRUE(has(*plan, "concat by placement")) << *plan;
  EXPECT_TRUE(has(*plan, "  cat2: output cat2 in buffer #2 at +0, no kernel\n")) << *plan;
  EXPECT_TRUE(has(*plan, "copied (the network input)")) << *plan;
  Compiled again;
  ASSERT_TRUE(compile_graph(g, o, &again, &err)) << err;
  ASSERT_EQ(again.files.size(), c.files.size());
  for (size_t i = 0; i < c.files.size(); ++i) EXPECT_EQ(again.files[i].text, c.files[i].text);
}

void run(const Graph& g, Target target, const std::string& planner, int passes,
         const char* api = "rt", int64_t l1 = kDefaultL1Budget) {
  std::string why;
  if (!target_available(target, &why)) GTEST_SKIP() << why;
  SCOPED_TRACE(planner + " passes " + std::to_string(passes) + " api " + api);
  RunOptions o;
  o.target = target;
  o.compile.source_name = g.name + ".yaml";
  o.compile.tiling.l1_budget = l1;
  o.compile.api = find_api(api);
  o.compile.memory.planner = planner;
  o.compile.memory.reorder = passes & 1;
  o.compile.memory.inplace_eltwise = passes & 2;
  o.compile.memory.prefetch_weights = passes & 4;
  if (passes & 4) o.compile.memory.weight_chunk_bytes = 256;
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  for (const LayerResult& l : r.layers) EXPECT_TRUE(l.match) << l.name;
  EXPECT_TRUE(r.reference_checked);
  EXPECT_TRUE(r.bit_exact);
}

TEST(Concat, BitExactOnTheHost) {
  const Graph g = example();
  for (const char* p : {"two-stack", "one-stack", "offset"})
    for (int passes = 0; passes < 8; ++passes) run(g, Target::kHost, p, passes);
  run(g, Target::kHost, "two-stack", 0, "pmsis");
}

TEST(Concat, BitExactOnTheEmulator) {
  const Graph g = example();
  run(g, Target::kEmu, "two-stack", 0);
  run(g, Target::kEmu, "offset", 7);
  run(g, Target::kEmu, "one-stack", 4, "pmsis");
}

TEST(Concat, CopiesInTilesThroughASmallL1) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_text(kWideCopy, "wide_copy.yaml", &g, &err)) << err;
  TilingOptions to;
  to.l1_budget = 1024;
  TilingPlan tp;
  ASSERT_TRUE(tile_graph(g, to, &tp, &err)) << err;
  EXPECT_GT(tp.nodes[1].best.n_h, 1) << tp.nodes[1].best.label();
  EXPECT_EQ(tp.nodes[1].nk.copy_elems, (std::vector<int64_t>{0, 2400, 2400}));
  run(g, Target::kHost, "two-stack", 0, "rt", 1024);
  run(g, Target::kEmu, "two-stack", 0, "rt", 1024);
  run(g, Target::kEmu, "offset", 0, "pmsis", 1024);
}

}  // namespace
}  // namespace at
