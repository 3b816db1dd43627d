// eval and stream through the CLI (in memory): on a synthetic DroNet with generated frames,
// and on the HiMax development frames when ../shared is present.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "app/metrics.h"
#include "app/progress.h"
#include "cli/commands.h"
#include "front/parse.h"
#include "ref/executor.h"
#include "ref/input.h"
#include "ref/weights.h"
#include "test_files.h"

namespace at {
namespace {

using namespace app::testing;

// Progress goes to stderr only when asked for (the test's stderr is not a terminal), and
// never changes stdout.
TEST(CliApp, ProgressOnlyWhenAskedFor) {
  if (app::stderr_is_tty()) GTEST_SKIP() << "stderr is a terminal: the progress bar is shown";
  const std::string graph = kGraphs + "/dronet_synthetic.yaml";
  const std::string d = app::testing::scratch_dir();
  for (int i = 1; i <= 2; ++i)
    app::testing::write_pgm(d + "/frame_" + std::to_string(i) + ".pgm", 324, 244, uint32_t(i));
  app::testing::write_file(d + "/labels.txt", "0\n1\n");
  const Out quiet = run({"eval", graph, "--dataset", d});
  ASSERT_EQ(quiet.rc, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  const Out shown = run({"eval", graph, "--dataset", d, "--progress"});
  ASSERT_EQ(shown.rc, 0) << shown.err;
  EXPECT_EQ(shown.err, "eval: 1/2 frames\neval: 2/2 frames\n");
  EXPECT_EQ(shown.out, quiet.out);
}

// The reference executor's (steering, collision) on one frame.
std::pair<int, int> ref_outputs(const std::string& graph, const std::string& weights,
                                const std::string& frame) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(graph, &g, &err)) << err;
  ref::WeightSet w;
  std::vector<int16_t> x;
  ref::RefResult r;
  EXPECT_TRUE(ref::load_weights(g, weights, &w, &err)) << err;
  EXPECT_TRUE(ref::load_input(g, frame, &x, &err)) << err;
  EXPECT_TRUE(ref::run_reference(g, w, x, &r, &err)) << err;
  return {r.outputs[size_t(g.producer("steering"))][0],
          r.outputs[size_t(g.producer("collision"))][0]};
}

// A small labelled dataset of random frames: two sequences of two frames.
std::string synthetic_dataset() {
  const std::string d = app::testing::scratch_dir();
  uint32_t seed = 1;
  for (const char* s : {"seq_1", "seq_2"}) {
    for (int i = 1; i <= 2; ++i)
      app::testing::write_pgm(d + "/" + s + "/frame_" + std::to_string(i) + ".pgm", 324, 244,
                              seed++);
    app::testing::write_file(d + "/" + s + "/labels.txt", "0\n1\n");
  }
  return d;
}

TEST(Eval, SyntheticDronetMatchesTheReference) {
  const std::string d = synthetic_dataset();
  const std::string graph = kGraphs + "/dronet_synthetic.yaml";
  Out r = run({"eval", graph, "--dataset", d, "--csv", d + "/out.csv", "--no-progress"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("graph dronet_synthetic, target ref, 4 frames in 2 sequences\n", 0), 0u)
      << r.out;
  app::Confusion c;
  std::string csv =
      "sequence,frame,label,steering_raw,collision_raw,steering,"
      "collision_probability,predicted\n";
  for (const char* s : {"seq_1", "seq_2"})
    for (int i = 1; i <= 2; ++i) {
      const std::string name = std::string(s) + "/frame_" + std::to_string(i) + ".pgm";
      const auto [st, co] = ref_outputs(graph, "", d + "/" + name);
      const bool pred = app::predicts_collision(int16_t(co), 11);
      c.add(pred, i == 2);
      // The frame's table row carries the reference's raw outputs.
      std::istringstream rows(r.out);
      std::string line;
      bool found = false;
      while (std::getline(rows, line))
        if (line.rfind(name + " ", 0) == 0) {
          std::istringstream fields(line);
          std::string n, label, steering, collision;
          fields >> n >> label >> steering >> collision;
          EXPECT_EQ(steering, std::to_string(st)) << line;
          EXPECT_EQ(collision, std::to_string(co)) << line;
          found = true;
        }
      EXPECT_TRUE(found) << name << "\n" << r.out;
      char row[200];
      std::snprintf(row, sizeof row, "%s,frame_%d.pgm,%d,%d,%d,%.6f,%.6f,%d\n", s, i, i == 2, st,
                    co, std::ldexp(double(st), -11), app::collision_probability(int16_t(co), 11),
                    int(pred));
      csv += row;
    }
  char want[100];
  std::snprintf(want, sizeof want, "\naccuracy %.3f, F1 %.3f ", c.accuracy(), c.f1());
  EXPECT_TRUE(has(r.out, want)) << want << "\n" << r.out;
  EXPECT_EQ(read(d + "/out.csv"), csv);
  // --summary drops the per-frame table, not the metrics.
  Out s = run({"eval", graph, "--dataset", d, "--summary", "--no-progress"});
  ASSERT_EQ(s.rc, 0) << s.err;
  EXPECT_FALSE(has(s.out, "seq_1/frame_1.pgm"));
  EXPECT_TRUE(has(s.out, want));
  // Progress goes to stderr only, as plain lines when it is not a terminal (--progress).
  Out p = run({"eval", graph, "--dataset", d, "--summary", "--progress"});
  EXPECT_EQ(p.out, s.out);
  EXPECT_TRUE(has(p.err, "eval: 4/4 frames\n")) << p.err;
}

TEST(Eval, Errors) {
  const std::string graph = kGraphs + "/dronet_synthetic.yaml";
  Out r = run({"eval", graph});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(has(r.err, "--dataset DIR is required")) << r.err;
  const std::string d = synthetic_dataset();
  r = run({"eval", graph, "--dataset", d, "--target", "gpu"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "autotiler eval: unknown target 'gpu' (expected ref, host or emu)\n");
  app::testing::write_file(d + "/seq_2/labels.txt", "0\n2\n");
  r = run({"eval", graph, "--dataset", d, "--no-progress"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, d + "/seq_2/labels.txt:2:1: error: a label is 0 or 1, not '2'\n");
  r = run({"eval", kGraphs + "/examples/tiny_residual.yaml", "--dataset", d});
  EXPECT_EQ(r.rc, 1);
  EXPECT_TRUE(has(r.err, "error: the graph needs two one-element outputs named 'steering'"))
      << r.err;
}

TEST(Eval, HimaxDev) {
  if (!std::ifstream(kHimax + "/test_2/labels.txt") ||
      !std::ifstream(kWeights + "/bias_conv2d_1.hex"))
    GTEST_SKIP() << "../shared/himax-dev or ../shared/pulp-dronet-v1 absent";
  const std::string d = app::testing::scratch_dir();
  Out r = run({"eval", kGraphs + "/dronet.yaml", "--weights", kWeights, "--dataset", kHimax,
               "--csv", d + "/himax.csv", "--no-progress"});
  ASSERT_EQ(r.rc, 0) << r.err;
  // The release's recorded outputs of frame_1 and frame_22 (../shared/pulp-dronet-v1/README).
  EXPECT_TRUE(has(r.out, "\ntest_2/frame_1.pgm       0       134     -23937 ")) << r.out;
  EXPECT_TRUE(has(r.out, "\ntest_2/frame_22.pgm      1       193      -6018 ")) << r.out;
  EXPECT_TRUE(has(r.out, "\naccuracy 0.765, F1 0.500 ")) << r.out;
  const std::string csv = read(d + "/himax.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 35);
  EXPECT_TRUE(has(csv, "\ntest_2,frame_22.pgm,1,193,-6018,0.094238,0.050284,0\n")) << csv;
}

TEST(Stream, CameraBoundAndComputeBound) {
  const std::string d = app::testing::scratch_dir();
  for (int i = 1; i <= 3; ++i)
    app::testing::write_pgm(d + "/frame_" + std::to_string(i) + ".pgm", 324, 244, uint32_t(i));
  const std::string graph = kGraphs + "/dronet_synthetic.yaml";
  // A slow camera: 2 fps against 100 ms inferences.
  Out slow = run({"stream", graph, "--frames", d, "--camera-fps", "2", "--compute-ms", "100",
                  "--no-progress"});
  ASSERT_EQ(slow.rc, 0) << slow.err;
  EXPECT_TRUE(has(slow.out, "\nachieved 2.000 fps over 3 frames, camera-bound;")) << slow.out;
  // A fast camera: 1000 fps; the rate is 1 / (100 ms + the 12-byte SPI send at 10 MHz).
  Out fast = run({"stream", graph, "--frames", d, "--camera-fps", "1000", "--compute-ms", "100",
                  "--no-progress"});
  ASSERT_EQ(fast.rc, 0) << fast.err;
  EXPECT_TRUE(has(fast.out, "\nachieved 9.999 fps over 3 frames, compute-bound;")) << fast.out;
  EXPECT_TRUE(has(fast.out, "SPI send 0.0096 ms/frame (not overlapped)")) << fast.out;
  // Same outputs either way; only the timing differs.
  EXPECT_EQ(slow.out.substr(0, slow.out.find("result ms")),
            fast.out.substr(0, fast.out.find("result ms")));
  const auto [st, co] = ref_outputs(graph, "", d + "/frame_2.pgm");
  EXPECT_TRUE(has(slow.out, "\nframe_2.pgm ")) << slow.out;
  std::istringstream rows(slow.out.substr(slow.out.find("\nframe_2.pgm ") + 1));
  std::string name, steering, collision;
  rows >> name >> steering >> collision;
  EXPECT_EQ(steering, std::to_string(st));
  EXPECT_EQ(collision, std::to_string(co));
}

TEST(Stream, Errors) {
  const std::string graph = kGraphs + "/dronet_synthetic.yaml";
  Out r = run({"stream", graph});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(has(r.err, "--frames DIR is required")) << r.err;
  r = run({"stream", graph, "--frames", ".", "--camera-fps", "fast"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err,
            "autotiler stream: --camera-fps: expected a number in [0.001, 1e6], not 'fast'\n");
  const std::string d = app::testing::scratch_dir();
  r = run({"stream", graph, "--frames", d});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, d + ": error: no frame_N.pgm files\n");
}

TEST(Stream, HimaxDevCommands) {
  if (!std::ifstream(kHimax + "/test_2/labels.txt") ||
      !std::ifstream(kWeights + "/bias_conv2d_1.hex"))
    GTEST_SKIP() << "../shared/himax-dev or ../shared/pulp-dronet-v1 absent";
  const std::string d = app::testing::scratch_dir();
  Out r = run({"stream", kGraphs + "/dronet.yaml", "--weights", kWeights, "--frames",
               kHimax + "/test_2", "--camera-fps", "30", "--compute-ms", "166.7", "--csv",
               d + "/s.csv", "--no-progress"});
  ASSERT_EQ(r.rc, 0) << r.err;
  // The paper's efficient point: 6 fps, compute-bound against a 30 fps camera.
  EXPECT_TRUE(has(r.out, "\nachieved 5.998 fps over 34 frames, compute-bound;")) << r.out;
  const std::string csv = read(d + "/s.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 35);
  // frame_1: c = sigmoid(-23937 / 2048), p_1 = 0.7 c; steering 134 / 2048, s_1 = 0.7 q.
  EXPECT_TRUE(has(csv, "\nframe_1.pgm,134,-23937,0.000008,0.000006,0.045801,0.999994,0.071944,0,"))
      << csv;
}

}  // namespace
}  // namespace at
