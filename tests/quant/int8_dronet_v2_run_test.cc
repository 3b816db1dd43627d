// PULP-DroNet v2 quantised to int8 from calibration/*.jpg, tiled, planned, generated and
// run: every layer's output bit-exact with the integer reference (ref/int8_executor.h) on
// the host for the 9 frames and the whole of himax-dev/test_2, and on gap8-emu for a few
// frames (a frame takes seconds there); both targets print the same outputs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "app/engine.h"
#include "codegen/api.h"
#include "codegen/deploy.h"
#include "codegen/file_writer.h"
#include "dronet_v2.h"
#include "flow/compile.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "pmsis_vendor.h"
#include "quant/write.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace at::quant {
namespace {

class Int8DronetV2 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string err;
    v_ = new testing::DronetV2;
    if (!testing::load_dronet_v2(AT_SHARED_DIR, v_, &err)) {
      why_ = err;
      return;
    }
    q_ = new Quantized;
    QuantizeOptions o;
    o.scheme = Scheme::kInt8;
    if (!quantize(v_->g, testing::float_params(v_->fp), v_->run, v_->calib, o, q_, &err))
      why_ = "quantize: " + err;
  }
  static void TearDownTestSuite() {
    delete q_;
    delete v_;
    q_ = nullptr;
    v_ = nullptr;
  }

  // The frames of one set, by name (test_2, frames).
  static std::vector<std::string> set(const std::string& name) {
    for (const auto& [n, files] : v_->sets)
      if (n == name) return files;
    return {};
  }

  // The first frame of test_2 as the graph's input (a HiMax frame, cropped as the graph says).
  static void first_test2_frame(std::vector<int16_t>* x) {
    const std::vector<std::string> t2 = set("test_2");
    ASSERT_FALSE(t2.empty());
    std::string err;
    ASSERT_TRUE(ref::load_input(q_->g, t2.front(), x, &err)) << err;
  }

  // One frame through generate and run on target: bit-exact with the reference.
  static void run_frame(Target target, const std::string& path, std::vector<OutputValues>* out) {
    std::vector<int16_t> x;
    std::string err;
    // The 9 frames are already cropped to the input's 200x200; test_2's are HiMax frames.
    Graph cropped = q_->g;
    cropped.input.frame_w = cropped.input.frame_h = 0;
    cropped.input.crop_x = cropped.input.crop_y = 0;
    const bool frame = path.find("/frames/") != std::string::npos;
    ASSERT_TRUE(ref::load_input(frame ? cropped : q_->g, path, &x, &err)) << err;
    RunOptions o;
    o.target = target;
    o.input = &x;
    o.weights = &q_->w;
    RunResult r;
    ASSERT_TRUE(run_graph(q_->g, o, &r, &err)) << path << ": " << err;
    EXPECT_TRUE(r.bit_exact) << path << ": " << r.mismatches << " mismatches\n" << layer_table(r);
    ASSERT_FALSE(r.layers.empty());
    *out = r.outputs;
  }

  static testing::DronetV2* v_;
  static Quantized* q_;
  static std::string why_;
};

testing::DronetV2* Int8DronetV2::v_ = nullptr;
Quantized* Int8DronetV2::q_ = nullptr;
std::string Int8DronetV2::why_;

TEST_F(Int8DronetV2, HostBitExactOnFramesAndTest2) {
  if (!why_.empty()) GTEST_SKIP() << why_;
  std::vector<std::string> files = set("frames");
  const std::vector<std::string> t2 = set("test_2");
  ASSERT_EQ(files.size(), 9u);
  ASSERT_EQ(t2.size(), 34u);
  files.insert(files.end(), t2.begin(), t2.end());
  for (const std::string& f : files) {
    std::vector<OutputValues> out;
    run_frame(Target::kHost, f, &out);
  }
}

TEST_F(Int8DronetV2, EmuBitExactAndAsTheHost) {
  if (!why_.empty()) GTEST_SKIP() << why_;
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  const std::vector<std::string> frames = set("frames"), t2 = set("test_2");
  ASSERT_FALSE(frames.empty());
  ASSERT_FALSE(t2.empty());
  for (const std::string& f : {frames.front(), t2.front(), t2.back()}) {
    std::vector<OutputValues> host, emu;
    run_frame(Target::kHost, f, &host);
    run_frame(Target::kEmu, f, &emu);
    ASSERT_EQ(host.size(), emu.size());
    for (size_t i = 0; i < host.size(); ++i) EXPECT_EQ(host[i].values, emu[i].values) << f;
  }
}

// Weights streamed from L3 within 200 KB of L2 (`run --stream --l2-capacity 204800`): the
// large convs' packed int8 weights in chunks of output channels, each layer's reads issued
// while the previous layer runs; bit-exact on both targets, the same outputs, the plan's
// peak within the capacity (docs/int8.md: 155.0 KB, 93% of the L3 time hidden).
TEST_F(Int8DronetV2, StreamedWeightsWithinTwoHundredKilobytes) {
  if (!why_.empty()) GTEST_SKIP() << why_;
  std::vector<int16_t> x;
  ASSERT_NO_FATAL_FAILURE(first_test2_frame(&x));
  std::string err;
  std::vector<OutputValues> first;
  for (Target target : {Target::kHost, Target::kEmu}) {
    std::string why;
    if (target == Target::kEmu && !target_available(target, &why)) GTEST_SKIP() << why;
    RunOptions o;
    o.target = target;
    o.input = &x;
    o.weights = &q_->w;
    o.compile.memory.prefetch_weights = true;
    o.compile.memory.weight_chunk_bytes = 16384;
    o.compile.memory.l2_capacity = 204800;
    RunResult r;
    ASSERT_TRUE(run_graph(q_->g, o, &r, &err)) << err;
    EXPECT_TRUE(r.bit_exact) << r.mismatches << " mismatches\n" << layer_table(r);
    EXPECT_LE(r.l2_peak, 204800);
    int chunked = 0;
    for (const mem::WeightStream& ws : r.compiled.memory.stream) chunked += ws.chunks > 1;
    EXPECT_GE(chunked, 2) << "Conv_20's and Conv_23's weights come in chunks";
    if (first.empty()) {
      first = r.outputs;
    } else {
      ASSERT_EQ(first.size(), r.outputs.size());
      for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].values, r.outputs[i].values);
    }
  }
}

// The PMSIS variant (`run --api pmsis`): bit-exact on both targets, every layer's output
// that of the runtime-API build, and on gap8-emu the frame's cycles within 1% of it
// (docs/board.md; the layers below 3,000 cycles differ by several percent there).
TEST_F(Int8DronetV2, PmsisAsTheRuntimeApi) {
  if (!why_.empty()) GTEST_SKIP() << why_;
  std::vector<int16_t> x;
  ASSERT_NO_FATAL_FAILURE(first_test2_frame(&x));
  std::string err;
  for (Target target : {Target::kHost, Target::kEmu}) {
    std::string why;
    if (target == Target::kEmu && !target_available(target, &why)) GTEST_SKIP() << why;
    RunResult r[2];
    for (int k = 0; k < 2; ++k) {
      RunOptions o;
      o.target = target;
      o.input = &x;
      o.weights = &q_->w;
      o.compile.api = find_api(k ? "pmsis" : "rt");
      o.compile.memory.prefetch_weights = true;
      o.compile.memory.weight_chunk_bytes = 16384;
      ASSERT_TRUE(run_graph(q_->g, o, &r[k], &err)) << err;
      EXPECT_TRUE(r[k].bit_exact) << r[k].mismatches << " mismatches\n" << layer_table(r[k]);
    }
    ASSERT_EQ(r[0].layers.size(), r[1].layers.size());
    for (size_t i = 0; i < r[0].layers.size(); ++i)
      EXPECT_EQ(r[0].layers[i].hash, r[1].layers[i].hash) << r[0].layers[i].name;
    ASSERT_EQ(r[0].outputs.size(), r[1].outputs.size());
    for (size_t i = 0; i < r[0].outputs.size(); ++i)
      EXPECT_EQ(r[0].outputs[i].values, r[1].outputs[i].values);
    if (target == Target::kEmu) {
      const double a = double(r[0].total_cycles), b = double(r[1].total_cycles);
      EXPECT_LT(std::abs(b - a) / a, 0.01) << a << " " << b;
    }
  }
}

// `generate --api pmsis` of v2 compiles with -Wall -Werror against the vendor's PMSIS
// headers, for the host and GAP8 (the int8 kernels' header travels with the output).
TEST_F(Int8DronetV2, PmsisCompilesAgainstTheVendorHeaders) {
  if (!why_.empty()) GTEST_SKIP() << why_;
  const std::string vendor = std::string(AT_SHARED_DIR) + "/pmsis_api/include";
  if (!std::filesystem::exists(vendor + "/pmsis/cluster/dma/cl_dma.h"))
    GTEST_SKIP() << vendor << " not found: the vendor-header compile check is skipped";
  const std::string dir = std::filesystem::temp_directory_path().string() + "/at-int8-v2-pmsis-" +
                          std::to_string(getpid());
  CompileOptions opt;
  opt.source_name = "model_original_himax.yaml";
  opt.api = find_api("pmsis");
  opt.memory.prefetch_weights = true;
  opt.memory.weight_chunk_bytes = 16384;
  Compiled c;
  std::string err;
  ASSERT_TRUE(compile_graph(q_->g, opt, &c, &err)) << err;
  // The GAP SDK project's files too (its bk/ folder: the kernels' sources and headers).
  std::vector<GeneratedFile> files = c.files;
  for (GeneratedFile& f :
       deployment_files(DeployInput{q_->g, c.memory, *opt.api, opt.source_name, {}}))
    files.push_back(std::move(f));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(write_files(dir + "/out", files, &err)) << err;
  std::string sources;
  for (const GeneratedFile& f : c.files)
    if (f.name.size() > 2 && f.name.substr(f.name.size() - 2) == ".c" &&
        f.name.find('/') == std::string::npos)
      sources += dir + "/out/" + f.name + " ";
  ASSERT_FALSE(sources.empty());
  const std::vector<ProcessResult> r = test::compile_for_host_and_gap8(
      dir, test::pmsis_vendor_flags(AT_SOURCE_DIR, vendor, dir + "/out"),
      sources + AT_SOURCE_DIR "/runtime/pmsis/src/pmsis.c");
  for (const ProcessResult& p : r) EXPECT_EQ(p.status, 0) << p.out << p.err;
  std::filesystem::remove_all(dir);
}

// eval's path: the camera application fed test_2's frames by the camera, outputs read back
// from SPI: the host's per-frame outputs are the integer reference's, gap8-emu's the host's
// (a few frames there; `autotiler eval --target emu` runs all 34 alike, docs/int8.md).
TEST_F(Int8DronetV2, CameraApplicationAsTheReference) {
  if (!why_.empty()) GTEST_SKIP() << why_;
  const std::vector<std::string> t2 = set("test_2");
  ASSERT_EQ(t2.size(), 34u);
  // The application reads its parameters from files, as `autotiler eval` does.
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/at-int8-v2-" + std::to_string(getpid());
  Quantized q = *q_;
  std::string path, err;
  ASSERT_TRUE(write_quantized(&q, dir, &path, &err)) << err;
  Graph g;
  ASSERT_TRUE(parse_graph_file(path, &g, &err)) << err;
  ref::WeightSet w;
  ASSERT_TRUE(ref::load_weights(g, "", &w, &err)) << err;
  app::OutputMap m;
  ASSERT_TRUE(app::map_outputs(g, &m, &err, "86", "89")) << err;
  auto frames = [&](app::Target t, const std::vector<std::string>& paths) {
    app::FramesRun r;
    std::string e;
    EXPECT_TRUE(app::run_frames(t, g, w, m, paths, app::FramesOptions{}, &r, &e)) << e;
    std::vector<std::pair<int, int>> v;
    for (const app::Inference& i : r.frames) v.push_back({i.out.steering, i.out.collision});
    return v;
  };
  const auto ref = frames(app::Target::kRef, t2);
  ASSERT_EQ(ref.size(), t2.size());
  EXPECT_EQ(frames(app::Target::kHost, t2), ref);
  std::string why;
  if (!target_available(Target::kEmu, &why)) GTEST_SKIP() << why;
  const std::vector<std::string> few(t2.begin(), t2.begin() + 3);
  const std::vector<std::pair<int, int>> ref3(ref.begin(), ref.begin() + 3);
  EXPECT_EQ(frames(app::Target::kEmu, few), ref3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace at::quant
