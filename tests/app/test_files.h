// Scratch folders, files, PGM frames and the command run in memory, for the app tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli_capture.h"

namespace at::app::testing {

// A fresh, empty folder under the test temp dir named after the running test.
inline std::string scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) /
      (std::string("app_") + info->test_suite_name() + "_" + info->name() + "_" +
       std::to_string(getpid()));  // build trees of one machine may run the same test at once
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline void write_file(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The autotiler command, run in memory.
using Out = at::test::CliOut;
inline Out run(const std::vector<std::string>& args) {
  return at::test::run_cli(args);
}

// The graphs of the tree and the data beside it (../shared: the release, the HiMax frames).
inline const std::string kGraphs = AT_GRAPHS_DIR;
inline const std::string kShared = AT_SHARED_DIR;
inline const std::string kWeights = kShared + "/pulp-dronet-v1/weights";
inline const std::string kHimax = kShared + "/himax-dev";

// A w x h P5 frame whose pixels are a deterministic pattern of seed.
inline void write_pgm(const std::string& path, int w, int h, uint32_t seed) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  uint32_t x = seed * 2654435761u + 1;
  for (int i = 0; i < w * h; ++i) {
    x = x * 1664525u + 1013904223u;
    s += char(x >> 24);
  }
  write_file(path, s);
}

}  // namespace at::app::testing
