// ONNX's backend node tests (libonnx-testdata) for every supported op: each passes or is
// rejected with a located error; none fails. docs/onnx-conformance.md is this run's table.
#include "conformance.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace at::onnx_test {
namespace {

TEST(OnnxConformance, EverySupportedOpTestPassesOrIsRejected) {
  const std::string dir = AT_ONNX_TESTDATA;
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "no " << dir << " (Debian package libonnx-testdata)";
  const std::vector<ConformanceCase> cases = run_conformance(dir);
  int passed = 0, counted = 0;
  for (const ConformanceCase& c : cases) {
    if (c.status == ConformanceCase::Status::kNotCounted) continue;
    ++counted;
    EXPECT_NE(c.status, ConformanceCase::Status::kFailed) << c.name << ": " << c.detail;
    passed += c.status == ConformanceCase::Status::kPassed;
  }
  EXPECT_GT(counted, 100);
  EXPECT_GE(passed, 54);
  // The table in docs/ is this run's (regenerate it with the command it names).
  std::ifstream f(std::string(AT_SOURCE_DIR) + "/docs/onnx-conformance.md");
  std::stringstream doc;
  doc << f.rdbuf();
  EXPECT_EQ(doc.str(), conformance_markdown(cases))
      << "docs/onnx-conformance.md is stale: build/tests/onnx/onnx_conformance > "
         "docs/onnx-conformance.md";
}

}  // namespace
}  // namespace at::onnx_test
