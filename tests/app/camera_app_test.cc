// The generated camera application (codegen/app_main_emit.h) run through the flow: outputs
// equal the reference executor's on the host and on gap8-emu, and the streaming frame rate
// measured on the emulator is camera-bound with a slow camera, compute-bound with a fast
// one, in agreement with the acquisition model. On the HiMax frames (when ../shared is
// there): host eval of every frame and emu eval of a fixed subset equal the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/camera_app.h"
#include "app/engine.h"
#include "cli/commands.h"
#include "codegen/app_main_emit.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "ref/weights.h"
#include "test_files.h"

namespace at {
namespace {

using namespace app::testing;

const std::string kTiny = AT_APP_GRAPHS_DIR "/tiny_camera.yaml";

bool emu_available(std::string* why) {
  return target_available(at::Target::kEmu, why);
}

std::vector<std::string> random_frames(const std::string& d, int n) {
  std::vector<std::string> paths;
  for (int i = 1; i <= n; ++i) {
    paths.push_back(d + "/frame_" + std::to_string(i) + ".pgm");
    app::testing::write_pgm(paths.back(), 324, 244, uint32_t(40 + i));
  }
  return paths;
}

TEST(AppMainEmit, NeedsACameraInputAndTheHeads) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(kGraphs + "/examples/tiny_residual.yaml", &g, &err)) << err;
  GeneratedFile f;
  EXPECT_FALSE(emit_app_main(g, {}, &f, &err));
  EXPECT_TRUE(has(err,
                  "tiny_residual.yaml: error: the camera application needs an input "
                  "cropped from the 324x244 HiMax frame"))
      << err;
  ASSERT_TRUE(parse_graph_file(kTiny, &g, &err)) << err;
  AppMainOptions o;
  o.source_name = "tiny_camera.yaml";
  o.nb_frames = 3;
  ASSERT_TRUE(emit_app_main(g, o, &f, &err)) << err;
  EXPECT_TRUE(
      has(f.text, "#define APP_CROP_X 146\n#define APP_CROP_Y 106\n#define APP_CROP_W 32\n"))
      << f.text;
  // Capture of k+1 queued before the inference of k.
  const size_t q = f.text.find("cap = rt_camera_capture_async(frame[(k + 1) & 1]);");
  const size_t inf = f.text.find("tiny_camera_run(l2, 0, 0);");
  ASSERT_NE(q, std::string::npos);
  ASSERT_NE(inf, std::string::npos);
  EXPECT_LT(q, inf);
  GeneratedFile again;
  ASSERT_TRUE(emit_app_main(g, o, &again, &err));
  EXPECT_EQ(f.text, again.text);  // deterministic
}

// The program's files: the network's with the chosen main.c in its place, in their order.
TEST(AppMainEmit, ProgramFilesChooseTheMain) {
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_file(kTiny, &g, &err)) << err;
  const std::vector<GeneratedFile> network = {
      {"tiny_camera.h", "h"}, {"main.c", "network main"}, {"plan.txt", "plan"}};
  std::vector<GeneratedFile> files;
  ASSERT_TRUE(program_files(g, network, ProgramMain{}, &files, &err)) << err;
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[1].text, "network main");
  ProgramMain camera;
  camera.camera = true;
  camera.app.nb_frames = 2;
  ASSERT_TRUE(program_files(g, network, camera, &files, &err)) << err;
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].text, "h");
  EXPECT_EQ(files[1].name, "main.c");
  EXPECT_TRUE(has(files[1].text, "#define APP_NB_FRAMES 2\n")) << files[1].text;
  EXPECT_EQ(files[2].text, "plan");
  ASSERT_TRUE(program_files(g, {network[0]}, camera, &files, &err)) << err;
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1].name, "main.c");
  ASSERT_TRUE(parse_graph_file(kGraphs + "/examples/tiny_residual.yaml", &g, &err)) << err;
  EXPECT_FALSE(program_files(g, network, camera, &files, &err));
}

// Per-frame outputs of one target for the tiny graph (or another).
std::vector<app::Inference> outputs(app::Target t, const std::vector<std::string>& frames,
                                    app::FramesRun* run_out = nullptr,
                                    const std::string& graph = kTiny) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(graph, &g, &err)) << err;
  ref::WeightSet w;
  EXPECT_TRUE(ref::load_weights(g, "", &w, &err)) << err;
  app::OutputMap om;
  EXPECT_TRUE(app::map_outputs(g, &om, &err)) << err;
  app::FramesRun run;
  EXPECT_TRUE(app::run_frames(t, g, w, om, frames, {}, &run, &err)) << err;
  if (run_out) *run_out = run;
  return run.frames;
}

TEST(CameraApp, HostAndEmulatorEqualTheReference) {
  const std::string d = app::testing::scratch_dir();
  const std::vector<std::string> frames = random_frames(d, 4);
  const auto ref = outputs(app::Target::kRef, frames);
  const auto host = outputs(app::Target::kHost, frames);
  ASSERT_EQ(ref.size(), 4u);
  ASSERT_EQ(host.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(host[k].out.steering, ref[k].out.steering) << k;
    EXPECT_EQ(host[k].out.collision, ref[k].out.collision) << k;
  }
  // Not all frames give the same outputs (the crop really changes between frames).
  EXPECT_TRUE(ref[0].out.steering != ref[1].out.steering ||
              ref[0].out.collision != ref[1].out.collision);
  std::string why;
  if (!emu_available(&why)) GTEST_SKIP() << why;
  app::FramesRun run;
  const auto emu = outputs(app::Target::kEmu, frames, &run);
  ASSERT_EQ(emu.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(emu[k].out.steering, ref[k].out.steering) << k;
    EXPECT_EQ(emu[k].out.collision, ref[k].out.collision) << k;
  }
  ASSERT_TRUE(run.timed);
  // Frame k+1's capture is queued before frame k's result is sent.
  for (size_t k = 0; k + 1 < 4; ++k) EXPECT_LT(run.capture_queued[k + 1], run.result[k]) << k;
}

// With concats: the camera frame copied into one, the heads reading another whose inputs
// are views in L2.
TEST(CameraApp, ConcatViewsEqualTheReference) {
  const std::string graph = AT_APP_GRAPHS_DIR "/tiny_camera_concat.yaml";
  const std::string d = app::testing::scratch_dir();
  const std::vector<std::string> frames = random_frames(d, 3);
  const auto ref = outputs(app::Target::kRef, frames, nullptr, graph);
  const auto host = outputs(app::Target::kHost, frames, nullptr, graph);
  ASSERT_EQ(ref.size(), 3u);
  ASSERT_EQ(host.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(host[k].out.steering, ref[k].out.steering) << k;
    EXPECT_EQ(host[k].out.collision, ref[k].out.collision) << k;
  }
  std::string why;
  if (!emu_available(&why)) GTEST_SKIP() << why;
  const auto emu = outputs(app::Target::kEmu, frames, nullptr, graph);
  ASSERT_EQ(emu.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(emu[k].out.steering, ref[k].out.steering) << k;
    EXPECT_EQ(emu[k].out.collision, ref[k].out.collision) << k;
  }
}

// The value after `key` in the stream command's output.
double after(const std::string& s, const std::string& key) {
  const size_t p = s.find(key);
  return p == std::string::npos ? -1 : std::stod(s.substr(p + key.size()));
}

TEST(CameraApp, StreamRateCameraBoundAndComputeBound) {
  std::string why;
  if (!emu_available(&why)) GTEST_SKIP() << why;
  const std::string d = app::testing::scratch_dir();
  random_frames(d, 5);
  // A slow camera: 5 fps against about a millisecond of compute at 50 MHz.
  Out slow = run(
      {"stream", kTiny, "--frames", d, "--target", "emu", "--camera-fps", "5", "--no-progress"});
  ASSERT_EQ(slow.rc, 0) << slow.err;
  EXPECT_TRUE(has(slow.out,
                  "\nmeasured on gap8-emu: 5.000 fps over 5 frames (SPI send stamps), "
                  "camera-bound (4 of 4 frames waited for the camera)"))
      << slow.out;
  EXPECT_TRUE(has(slow.out, "\nmodel (app/acquisition.h): 5.000 fps over 5 frames, camera-bound"))
      << slow.out;
  EXPECT_TRUE(has(slow.out, "\nacquisition: 2 frame buffers (the capture of k+1 overlaps"))
      << slow.out;
  // A fast camera: 60 fps, with the chip clocked at 1 MHz so that the same cycles take
  // longer than a frame period.
  Out fast = run({"stream", kTiny, "--frames", d, "--target", "emu", "--camera-fps", "60", "--mhz",
                  "1", "--no-progress"});
  ASSERT_EQ(fast.rc, 0) << fast.err;
  EXPECT_TRUE(has(fast.out, "frames (SPI send stamps), compute-bound (0 of 4 frames waited"))
      << fast.out;
  const double measured = after(fast.out, "measured on gap8-emu: ");
  const double model = after(fast.out, "model (app/acquisition.h): ");
  const double infer_ms = after(fast.out, "ms/frame), inference ");
  (void)infer_ms;
  EXPECT_LT(measured, 60.0);
  EXPECT_GT(measured, 0.0);
  // The model is fed the measured inference time; what it leaves out (the loop's own
  // waits and prints) is small.
  EXPECT_NEAR(measured, model, 0.05 * model) << fast.out;
  // Outputs identical whatever the timing.
  EXPECT_EQ(slow.out.substr(0, slow.out.find("in L2 ms")),
            fast.out.substr(0, fast.out.find("in L2 ms")));
}

bool himax_present() {
  return std::ifstream(kHimax + "/test_2/labels.txt").good() &&
         std::ifstream(kWeights + "/bias_conv2d_1.hex").good();
}

// The CSV rows of eval on one target, header dropped.
std::string eval_csv(const std::string& dataset, const std::string& target, const std::string& d,
                     std::string* out) {
  const std::string csv = d + "/" + target + ".csv";
  Out r = run({"eval", kGraphs + "/dronet.yaml", "--weights", kWeights, "--dataset", dataset,
               "--target", target, "--csv", csv, "--summary", "--no-progress"});
  EXPECT_EQ(r.rc, 0) << r.err;
  *out = r.out;
  const std::string s = read(csv);
  return s.substr(std::min(s.size(), s.find('\n') + 1));
}

TEST(CameraApp, HimaxDevHostEqualsTheReference) {
  if (!himax_present()) GTEST_SKIP() << "../shared/himax-dev or ../shared/pulp-dronet-v1 absent";
  const std::string d = app::testing::scratch_dir();
  std::string ref_out, host_out;
  const std::string ref = eval_csv(kHimax, "ref", d, &ref_out);
  const std::string host = eval_csv(kHimax, "host", d, &host_out);
  EXPECT_EQ(std::count(ref.begin(), ref.end(), '\n'), 34);
  EXPECT_EQ(host, ref);
  EXPECT_TRUE(has(host_out, "\naccuracy 0.765, F1 0.500 ")) << host_out;
}

TEST(CameraApp, HimaxDevEmulatorSubsetEqualsTheReference) {
  if (!himax_present()) GTEST_SKIP() << "../shared/himax-dev or ../shared/pulp-dronet-v1 absent";
  std::string why;
  if (!emu_available(&why)) GTEST_SKIP() << why;
  // A fixed subset (the whole set takes minutes on the emulator; docs/app.md has that
  // run): frames 1 and 22 (the release's recorded frames), as a dataset of their own.
  const std::string d = app::testing::scratch_dir();
  std::vector<int> labels;
  {
    std::ifstream f(kHimax + "/test_2/labels.txt");
    int v;
    while (f >> v) labels.push_back(v);
  }
  ASSERT_GE(labels.size(), 34u);
  std::string lab;
  int i = 1;
  for (int n : {1, 22}) {
    std::filesystem::create_directories(d + "/sub/test_2");
    std::filesystem::create_symlink(kHimax + "/test_2/frame_" + std::to_string(n) + ".pgm",
                                    d + "/sub/test_2/frame_" + std::to_string(i++) + ".pgm");
    lab += std::to_string(labels[size_t(n - 1)]) + "\n";
  }
  app::testing::write_file(d + "/sub/test_2/labels.txt", lab);
  std::string ref_out, emu_out;
  const std::string ref = eval_csv(d + "/sub", "ref", d, &ref_out);
  const std::string emu = eval_csv(d + "/sub", "emu", d, &emu_out);
  EXPECT_EQ(std::count(ref.begin(), ref.end(), '\n'), 2);
  EXPECT_EQ(emu, ref);
  // frame 22 (third column set: steering, collision) as the release recorded it.
  EXPECT_TRUE(has(emu, "\ntest_2,frame_2.pgm,1,193,-6018,")) << emu;
}

}  // namespace
}  // namespace at
