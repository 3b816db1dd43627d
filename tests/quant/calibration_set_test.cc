#include "quant/calibration_set.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace at::quant {
namespace {

TEST(CalibrationSet, SortedImagesAndTensorsOnly) {
  const auto dir = std::filesystem::temp_directory_path() / "at_quant_calibration_set_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char* f : {"b.JPG", "a.pgm", "README.md", "c.npy", "d.png", "e.jpeg", "labels.txt"})
    std::ofstream(dir / f) << "x";
  std::vector<std::string> files;
  std::string err;
  ASSERT_TRUE(list_calibration_files(dir.string(), &files, &err)) << err;
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(std::filesystem::path(f).filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"a.pgm", "b.JPG", "c.npy", "d.png", "e.jpeg"}));
  EXPECT_TRUE(is_npy_path(files[2]));
  EXPECT_FALSE(is_npy_path(files[0]));
  std::filesystem::remove(dir / "a.pgm");
  for (const char* f : {"b.JPG", "c.npy", "d.png", "e.jpeg"}) std::filesystem::remove(dir / f);
  EXPECT_FALSE(list_calibration_files(dir.string(), &files, &err));
  EXPECT_EQ(err, dir.string() +
                     ": error: no calibration files (.pgm, .jpg, .jpeg, .png or .npy) in the "
                     "folder\n");
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(list_calibration_files(dir.string(), &files, &err));
  EXPECT_EQ(err,
            dir.string() + ": error: the calibration folder does not exist or is not a folder\n");
}

}  // namespace
}  // namespace at::quant
