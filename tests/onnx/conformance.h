// ONNX's backend node tests (Debian's libonnx-testdata) through the importer and the float
// reference. A test counts when every node of its model is an op the importer supports;
// its inputs after the first are bound as initializers (the importer takes one input and
// reads weights and parameters from initializers). A counted test passes (import + float
// reference match its expected outputs within rtol 1e-3, atol 1e-7), is rejected (a located
// error: an attribute, shape or type outside the supported set), or fails (a defect).
#pragma once

#include <string>
#include <vector>

namespace at::onnx_test {

struct ConformanceCase {
  std::string name;  // "test_conv_with_strides_padding"
  std::string ops;   // the model's op types, "Conv"
  enum class Status { kNotCounted, kPassed, kRejected, kFailed } status = Status::kNotCounted;
  std::string detail;  // rejected: the importer's message; failed: what differs
};

// Every test_* folder of dir, sorted by name.
std::vector<ConformanceCase> run_conformance(const std::string& dir);

// docs/onnx-conformance.md: counts, then one row per counted test.
std::string conformance_markdown(const std::vector<ConformanceCase>& cases);

}  // namespace at::onnx_test
