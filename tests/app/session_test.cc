// The set-up eval and stream share (app/session.h): the target by name, the frames, the
// weights and the CSV file, the run over every frame, and their errors on the diagnostics
// stream.
#include "app/session.h"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "app/csv.h"
#include "front/parse.h"
#include "test_files.h"

namespace at::app {
namespace {

using testing::has;
using testing::read;
using testing::scratch_dir;
using testing::write_pgm;

const std::string kTiny = AT_APP_GRAPHS_DIR "/tiny_camera.yaml";

TEST(Session, TargetByName) {
  SessionOptions o;
  o.label = "stream";
  std::ostringstream diag;
  EXPECT_TRUE(set_target("emu", &o, diag));
  EXPECT_EQ(o.target, Target::kEmu);
  EXPECT_FALSE(set_target("gpu", &o, diag));
  EXPECT_EQ(diag.str(), "autotiler stream: unknown target 'gpu' (expected ref, host or emu)\n");
}

TEST(Session, RunsEveryFrameAndOpensTheCsv) {
  const std::string d = scratch_dir();
  for (int i = 1; i <= 3; ++i)
    write_pgm(d + "/frames/frame_" + std::to_string(i) + ".pgm", 324, 244, uint32_t(i));
  SessionOptions o;
  o.label = "stream";
  o.frames_dir = d + "/frames";
  o.csv = d + "/out.csv";
  o.csv_header = {"frame", "steering"};
  o.progress = false;
  Session s;
  std::string err;
  ASSERT_TRUE(parse_graph_file(kTiny, &s.graph, &err)) << err;
  std::ostringstream diag;
  ASSERT_TRUE(run_session(o, diag, &s)) << diag.str();
  ASSERT_EQ(s.frames.size(), 3u);
  ASSERT_EQ(s.run.frames.size(), 3u);
  EXPECT_EQ(s.frames[2].name, "frame_3.pgm");
  csv_row(s.csv.stream(), {s.frames[0].name, std::to_string(s.run.frames[0].out.steering)});
  ASSERT_TRUE(close_csv(o, &s, diag));
  EXPECT_EQ(read(o.csv),
            "frame,steering\nframe_1.pgm," + std::to_string(s.run.frames[0].out.steering) + "\n");
  EXPECT_EQ(diag.str(), "");
}

TEST(Session, ErrorsGoToTheDiagnostics) {
  const std::string d = scratch_dir();
  SessionOptions o;
  o.label = "eval";
  o.frames_dir = d;
  o.labelled = true;
  Session s;
  std::string err;
  ASSERT_TRUE(parse_graph_file(kTiny, &s.graph, &err)) << err;
  std::ostringstream diag;
  EXPECT_FALSE(run_session(o, diag, &s));
  EXPECT_TRUE(has(diag.str(), d + ": error: no labels.txt")) << diag.str();
}

// The generated application runs on copies of the frames: a frame it would refuse is
// refused before the build, naming the user's file (not the temporary copy).
TEST(Session, ABadFrameIsNamedAsTheUserGaveIt) {
  const std::string d = scratch_dir();
  write_pgm(d + "/frame_1.pgm", 324, 244, 1);
  testing::write_file(d + "/frame_2.pgm",
                      "P5\n324 244\n255\n" + std::string(324 * 244, '\x10') + "trailing");
  for (const char* target : {"host", "emu"}) {
    SessionOptions o;
    o.label = "stream";
    o.frames_dir = d;
    o.progress = false;
    ASSERT_TRUE(set_target(target, &o, std::cerr));
    Session s;
    std::string err;
    ASSERT_TRUE(parse_graph_file(kTiny, &s.graph, &err)) << err;
    std::ostringstream diag;
    EXPECT_FALSE(run_session(o, diag, &s));
    EXPECT_EQ(diag.str(),
              d + "/frame_2.pgm: error: the PGM raster has 79064 bytes, expected 79056\n");
  }
}

}  // namespace
}  // namespace at::app
