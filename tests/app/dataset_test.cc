// Walking frame folders and HiMax-layout datasets.
#include "app/dataset.h"

#include <gtest/gtest.h>

#include "test_files.h"

namespace at::app {
namespace {

using testing::scratch_dir;
using testing::write_file;

TEST(Dataset, NaturalOrder) {
  EXPECT_TRUE(natural_less("test_2", "test_10"));
  EXPECT_FALSE(natural_less("test_10", "test_2"));
  EXPECT_TRUE(natural_less("a", "b"));
  EXPECT_TRUE(natural_less("x9", "x10y"));
  EXPECT_TRUE(natural_less("frame", "frame_1"));
  EXPECT_FALSE(natural_less("same", "same"));
}

TEST(Dataset, FramesInNumericOrder) {
  const std::string d = scratch_dir();
  for (const char* n :
       {"frame_10.pgm", "frame_2.pgm", "frame_1.pgm", "other.pgm", "frame_x.pgm", "frame_3.txt"})
    write_file(d + "/" + n, "");
  std::vector<Frame> f;
  std::string err;
  ASSERT_TRUE(list_frames(d, &f, &err)) << err;
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].name, "frame_1.pgm");
  EXPECT_EQ(f[1].name, "frame_2.pgm");
  EXPECT_EQ(f[2].name, "frame_10.pgm");
  EXPECT_EQ(f[2].index, 10);
  EXPECT_EQ(f[2].label, -1);
}

TEST(Dataset, Errors) {
  const std::string d = scratch_dir();
  std::vector<Frame> f;
  std::string err;
  EXPECT_FALSE(list_frames(d + "/none", &f, &err));
  EXPECT_EQ(err, d + "/none: error: not a directory\n");
  EXPECT_FALSE(list_frames(d, &f, &err));
  EXPECT_EQ(err, d + ": error: no frame_N.pgm files\n");
  write_file(d + "/frame_1.pgm", "");
  write_file(d + "/frame_01.pgm", "");
  EXPECT_FALSE(list_frames(d, &f, &err));
  EXPECT_EQ(err, d + ": error: frame_01.pgm and frame_1.pgm have the same number\n");
  EXPECT_FALSE(load_dataset(d, &f, &err));
  EXPECT_EQ(err.rfind(d + ": error: no labels.txt in the folder or its sub-folders", 0), 0u) << err;
}

TEST(Dataset, HimaxLayout) {
  const std::string d = scratch_dir();
  for (const char* s : {"test_10", "test_2"}) {
    for (int i = 1; i <= 3; ++i)
      write_file(d + "/" + s + "/frame_" + std::to_string(i) + ".pgm", "");
  }
  write_file(d + "/test_2/labels.txt", "0\n1\n1");  // no final newline
  write_file(d + "/test_10/labels.txt", " 1 \n0\n0\n\n");
  write_file(d + "/notes/readme.txt", "");  // a folder without labels is not a sequence
  std::vector<Frame> f;
  std::string err;
  ASSERT_TRUE(load_dataset(d, &f, &err)) << err;
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[0].name, "test_2/frame_1.pgm");
  EXPECT_EQ(f[0].sequence, "test_2");
  EXPECT_EQ(f[0].label, 0);
  EXPECT_EQ(f[2].label, 1);
  EXPECT_EQ(f[3].name, "test_10/frame_1.pgm");
  EXPECT_EQ(f[3].label, 1);
  EXPECT_EQ(f[5].label, 0);
  // One sequence folder given directly.
  f.clear();
  ASSERT_TRUE(load_dataset(d + "/test_2", &f, &err)) << err;
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].name, "frame_1.pgm");
  EXPECT_EQ(f[0].sequence, "");
}

TEST(Dataset, BadLabels) {
  const std::string d = scratch_dir();
  write_file(d + "/s/frame_1.pgm", "");
  write_file(d + "/s/frame_2.pgm", "");
  write_file(d + "/s/labels.txt", "0\n");
  std::vector<Frame> f;
  std::string err;
  EXPECT_FALSE(load_dataset(d, &f, &err));
  EXPECT_EQ(err, d + "/s/labels.txt: error: 1 labels for 2 frames\n");
  write_file(d + "/s/labels.txt", "0\n  yes\n");
  EXPECT_FALSE(load_dataset(d, &f, &err));
  EXPECT_EQ(err, d + "/s/labels.txt:2:3: error: a label is 0 or 1, not 'yes'\n");
}

}  // namespace
}  // namespace at::app
