// onnx_conformance [DIR]: runs ONNX's backend node tests (default: libonnx-testdata's) and
// prints docs/onnx-conformance.md. Exit 1 when a counted test fails.
#include <iostream>

#include "conformance.h"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : AT_ONNX_TESTDATA;
  const auto cases = at::onnx_test::run_conformance(dir);
  std::cout << at::onnx_test::conformance_markdown(cases);
  for (const auto& c : cases)
    if (c.status == at::onnx_test::ConformanceCase::Status::kFailed) return 1;
  return 0;
}
