// The exploration of an int8 graph: a small float graph quantised to int8 (quant/quantize.h)
// runs through the compile flow on gap8-emu with its epilogues fused, and the report names
// the data type, charges its MAC utilisation against the 8-bit peak and has every figure.
// The JSON input takes the dtype per layer, with a located error for an unknown one.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "explore/flow_input.h"
#include "explore/power_model.h"
#include "explore/report.h"
#include "explore_test_util.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "quant/quantize.h"
#include "quantize_random.h"
#include "ref/float_ref.h"
#include "ref/int8_executor.h"
#include "ref/weights.h"
#include "tiling/fuse8.h"

namespace at::explore {
namespace {

// conv + max-pool (which fuse into one int8 node), relu (to uint8, not fused: the conv's int8
// type cuts its range), a second conv, a linear layer.
constexpr const char* kFloatGraph = R"(name: tiny8
dtype: float32
input:
  name: x
  shape: [1, 16, 16]
nodes:
  - name: conv1
    inputs: [x]
    output: c1
    prologue: [set_bias]
    body: [conv: {k: 3, pad: 1, out: 8}]
    weights: {synthetic: {seed: 1, range: [-64, 64]}}
    bias: {synthetic: {seed: 2, range: [-256, 255]}}
  - name: pool1
    inputs: [c1]
    output: p1
    body: [max_pool: {k: 2}]
  - name: relu1
    inputs: [p1]
    output: r1
    body: [relu]
  - name: conv2
    inputs: [r1]
    output: c2
    body: [conv: {k: 3, pad: 1, out: 8}]
    weights: {synthetic: {seed: 3, range: [-64, 64]}}
  - name: flat
    inputs: [c2]
    output: f
    body: [flatten]
  - name: fc
    inputs: [f]
    output: y
    body: [linear: {out: 2}]
    weights: {synthetic: {seed: 4, range: [-64, 64]}}
)";

void quantized_tiny(quant::Quantized* q, std::vector<int16_t>* input) {
  std::string err;
  ASSERT_TRUE(at::test::quantize_graph_text(kFloatGraph, "tiny8.yaml", 7, 4, q, input, &err, 0))
      << err;
}

TEST(ExploreInt8, ReportOfAQuantisedGraphOnTheEmulator) {
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  quant::Quantized q;
  std::vector<int16_t> x;
  ASSERT_NO_FATAL_FAILURE(quantized_tiny(&q, &x));
  const DType t0 = q.g.tensor(q.g.nodes[0].output)->dtype;
  ASSERT_TRUE(t0 == DType::kInt8 || t0 == DType::kUint8) << to_string(t0);
  std::vector<int> origin;
  const size_t fused = fuse_int8_epilogues(q.g, &origin).nodes.size();
  ASSERT_LT(fused, q.g.nodes.size()) << "the test graph must exercise the fusion";

  RunOptions o;
  o.target = Target::kEmu;
  o.input = &x;
  o.weights = &q.w;
  RunResult r;
  std::string err;
  ASSERT_TRUE(run_graph(q.g, o, &r, &err)) << err;
  ASSERT_TRUE(r.bit_exact) << layer_table(r);
  ASSERT_EQ(r.layers.size(), fused);

  ExploreInput in;
  ASSERT_TRUE(explore_input_from_run(q.g, r, o.emu_mhz, &in, &err)) << err;
  ASSERT_EQ(in.layers.size(), fused);
  EXPECT_NE(network_dtype(in.layers).find("int8"), std::string::npos) << network_dtype(in.layers);
  for (size_t i = 0; i < in.layers.size(); ++i) {
    const LayerFigures& l = in.layers[i];
    EXPECT_EQ(l.name, r.layers[i].name);
    EXPECT_TRUE(l.dtype == "int8" || l.dtype == "uint8") << l.name << ": " << l.dtype;
    EXPECT_GT(l.cluster_cycles, 0) << l.name;
    EXPECT_DOUBLE_EQ(cluster_peak_mac_per_cycle(l.dtype), 32);
    if (l.macs > 0) {
      EXPECT_NEAR(mac_utilisation(l), double(l.macs) / (double(l.cluster_cycles) * 32), 1e-12);
      EXPECT_LE(mac_utilisation(l), 1.0) << l.name;
    }
  }
  EXPECT_EQ(in.layers[0].kind, LayerKind::kConv);
  EXPECT_NE(in.layers[0].name.find('+'), std::string::npos) << "conv1 with its fused epilogues";
  EXPECT_TRUE(in.has_l2_plan);

  Report rep;
  ASSERT_TRUE(build_report(in, test::default_options(), &rep, &err)) << err;
  const nlohmann::json j = nlohmann::json::parse(report_json(rep));
  EXPECT_NE(j["dtype"].get<std::string>().find("int8"), std::string::npos);
  ASSERT_EQ(j["layers"].size(), fused);
  int64_t cycles = 0;
  for (const nlohmann::json& l : j["layers"]) {
    EXPECT_TRUE(l["dtype"] == "int8" || l["dtype"] == "uint8");
    EXPECT_EQ(l["peak_mac_per_cycle"].get<double>(), 32);
    EXPECT_GT(l["cluster_cycles"].get<int64_t>(), 0);
    cycles += l["cluster_cycles"].get<int64_t>() + l["l3_cycles"].get<int64_t>();
  }
  ASSERT_FALSE(j["operating_points"].empty());
  for (const nlohmann::json& p : j["operating_points"]) {
    EXPECT_GT(p["fps"].get<double>(), 0);
    EXPECT_GT(p["energy_mj"].get<double>(), 0);
  }
  ASSERT_EQ(j["paper_operating_points"].size(), 2u);
  // At FC = cluster = 50 MHz the frame is the emulated cycles at 50 MHz.
  int at_50 = 0;
  for (const nlohmann::json& p : j["operating_points"]) {
    if (p["op"]["f_fc_mhz"] != 50.0 || p["op"]["f_cl_mhz"] != 50.0) continue;
    ++at_50;
    EXPECT_NEAR(p["frame_ms"].get<double>(), double(cycles) / 50e3, 2e-6 * double(cycles) / 50e3);
  }
  EXPECT_EQ(at_50, 2);  // one per VDD
  const std::string html = report_html(rep);
  EXPECT_NE(html.find("Data type: " + network_dtype(in.layers)), std::string::npos);
  EXPECT_NE(html.find("<td>" + in.layers[0].dtype + "</td>"), std::string::npos);
}

TEST(ExploreInt8, JsonInputTakesTheDtype) {
  const std::string base = R"({"graph": "g", "layers": [{"name": "c", "kind": "conv", )"
                           R"("macs": 3200, "cluster_cycles": 1000)";
  ExploreInput in;
  std::string err;
  ASSERT_TRUE(parse_explore_json(base + "}]}", "a.json", &in, &err)) << err;
  EXPECT_EQ(in.layers[0].dtype, "fixed16");
  EXPECT_DOUBLE_EQ(mac_utilisation(in.layers[0]), 0.2);
  ASSERT_TRUE(parse_explore_json(base + R"(, "dtype": "int8"}]})", "a.json", &in, &err)) << err;
  EXPECT_EQ(in.layers[0].dtype, "int8");
  EXPECT_DOUBLE_EQ(mac_utilisation(in.layers[0]), 0.1);
  EXPECT_EQ(network_dtype(in.layers), "int8");
  EXPECT_FALSE(parse_explore_json(base + R"(, "dtype": "int4"}]})", "a.json", &in, &err));
  EXPECT_EQ(err.rfind("a.json:1:", 0), 0u) << err;
  EXPECT_NE(err.find("unknown dtype \"int4\" (expected one of fixed16, int8, uint8)"),
            std::string::npos)
      << err;
}

TEST(ExploreInt8, NetworkDtypeListsEachTypeOnce) {
  std::vector<LayerFigures> ls(4);
  ls[1].dtype = "uint8";
  ls[2].dtype = "int8";
  ls[3].dtype = "uint8";
  EXPECT_EQ(network_dtype(ls), "fixed16+uint8+int8");
}

}  // namespace
}  // namespace at::explore
