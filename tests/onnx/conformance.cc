#include "conformance.h"

#include <onnx/onnx_pb.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "front/onnx/model.h"
#include "front/onnx/onnx_ops.h"
#include "front/onnx/run_float.h"
#include "front/onnx/tensor.h"
#include "host_file.h"

namespace at::onnx_test {
namespace {

namespace fs = std::filesystem;
using onnx_in::Dense;
using Status = ConformanceCase::Status;

constexpr double kRtol = 1e-3, kAtol = 1e-7;  // ONNX's backend test tolerances

onnx::TensorProto to_proto(const std::string& name, const Dense& d) {
  onnx::TensorProto t;
  t.set_name(name);
  for (int64_t x : d.dims) t.add_dims(x);
  if (d.is_float) {
    t.set_data_type(onnx::TensorProto::FLOAT);
    for (float v : d.f) t.add_float_data(v);
  } else {
    t.set_data_type(onnx::TensorProto::INT64);
    for (int64_t v : d.i) t.add_int64_data(v);
  }
  return t;
}

// The model's own test data set 0, its extra inputs bound as initializers; false (with the
// reason, a located importer error) when it is not usable.
void run_case(const fs::path& dir, ConformanceCase* c) {
  const std::string model_path = (dir / "model.onnx").string();
  const std::string file = dir.filename().string() + "/model.onnx";
  std::vector<uint8_t> bytes;
  std::string err;
  onnx::ModelProto m;
  if (!gap8emu::read_input_file(model_path, onnx_in::kMaxModelBytes, &bytes, &err) ||
      !m.ParseFromArray(bytes.data(), int(bytes.size()))) {
    c->status = Status::kFailed;
    c->detail = "the test's model does not read: " + err;
    return;
  }
  std::set<std::string> ops;
  for (const onnx::NodeProto& n : m.graph().node()) ops.insert(n.op_type());
  for (const std::string& o : ops) c->ops += (c->ops.empty() ? "" : ", ") + o;
  for (const std::string& o : ops)
    if (!onnx_in::find_onnx_op(o)) return;  // not counted
  std::set<std::string> inits;
  for (const onnx::TensorProto& t : m.graph().initializer()) inits.insert(t.name());
  std::vector<std::string> inputs;
  for (const onnx::ValueInfoProto& v : m.graph().input())
    if (!inits.count(v.name())) inputs.push_back(v.name());
  const fs::path data = dir / "test_data_set_0";
  Dense x;
  for (size_t k = 0; k < inputs.size(); ++k) {
    Dense d;
    const std::string p = (data / ("input_" + std::to_string(k) + ".pb")).string();
    if (!onnx_in::read_tensor_file(p, &d, &err)) {
      // An input the reader cannot hold (a type the importer refuses too): the import says
      // why below, with the input unbound.
      continue;
    }
    if (k == 0)
      x = d;
    else
      *m.mutable_graph()->add_initializer() = to_proto(inputs[k], d);
  }
  const std::string bound = m.SerializeAsString();
  std::vector<std::vector<float>> got;
  std::vector<std::string> names;
  if (!onnx_in::import_and_run_float(bound.data(), bound.size(), file, x, &names, &got, &err)) {
    const bool located = err.rfind(file + ": ", 0) == 0 && err.find("error: ") != std::string::npos;
    c->status = located ? Status::kRejected : Status::kFailed;
    c->detail = err.substr(0, err.find('\n'));
    if (located) c->detail = c->detail.substr(file.size() + 2);
    return;
  }
  for (size_t k = 0; k < names.size(); ++k) {
    Dense want;
    const std::string p = (data / ("output_" + std::to_string(k) + ".pb")).string();
    if (!onnx_in::read_tensor_file(p, &want, &err) || !want.is_float) {
      c->status = Status::kFailed;
      c->detail = "expected output " + std::to_string(k) + " does not read: " + err;
      return;
    }
    if (int64_t(got[k].size()) != want.count()) {
      c->status = Status::kFailed;
      c->detail = "output " + names[k] + ": " + std::to_string(got[k].size()) +
                  " values, expected " + std::to_string(want.count());
      return;
    }
    for (size_t i = 0; i < got[k].size(); ++i) {
      const double g = got[k][i], w = want.f[i];
      const bool same = (std::isnan(g) && std::isnan(w)) || g == w ||
                        std::abs(g - w) <= kAtol + kRtol * std::abs(w);
      if (!same) {
        c->status = Status::kFailed;
        c->detail = "output " + names[k] + "[" + std::to_string(i) + "] = " + std::to_string(g) +
                    ", expected " + std::to_string(w);
        return;
      }
    }
  }
  c->status = Status::kPassed;
}

}  // namespace

std::vector<ConformanceCase> run_conformance(const std::string& dir) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && e.path().filename().string().rfind("test_", 0) == 0 &&
        fs::exists(e.path() / "model.onnx"))
      dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  std::vector<ConformanceCase> out;
  for (const fs::path& d : dirs) {
    ConformanceCase c;
    c.name = d.filename().string();
    run_case(d, &c);
    out.push_back(std::move(c));
  }
  return out;
}

std::string conformance_markdown(const std::vector<ConformanceCase>& cases) {
  int passed = 0, rejected = 0, failed = 0, counted = 0;
  for (const ConformanceCase& c : cases) {
    if (c.status == Status::kNotCounted) continue;
    ++counted;
    passed += c.status == Status::kPassed;
    rejected += c.status == Status::kRejected;
    failed += c.status == Status::kFailed;
  }
  std::string s =
      "# ONNX conformance: the backend node tests of libonnx-testdata\n\n"
      "Generated by `build/tests/onnx/onnx_conformance > docs/onnx-conformance.md` (the runner\n"
      "is `tests/onnx/conformance.cc`; `test_onnx` checks the same on every build). Each test\n"
      "of ONNX's own operator suite (Debian package `libonnx-testdata`, ONNX 1.12) whose\n"
      "model uses only ops the importer supports is imported, with its inputs after the\n"
      "first bound as initializers from its `test_data_set_0` (the importer takes one input\n"
      "and reads weights and parameters from initializers), run through the float reference\n"
      "(`ref`), and compared with its expected outputs within ONNX's tolerances (rtol 1e-3,\n"
      "atol 1e-7). A test that uses an attribute, shape or type outside the supported set is\n"
      "rejected with the importer's located error, quoted below. Tests of ops the importer\n"
      "does not support at all are not counted.\n\n";
  s += "| tests in the suite | counted | passed | rejected | failed |\n|---|---|---|---|---|\n";
  s += "| " + std::to_string(cases.size()) + " | " + std::to_string(counted) + " | " +
       std::to_string(passed) + " | " + std::to_string(rejected) + " | " + std::to_string(failed) +
       " |\n\n";
  s += "| test | ops | result | why (rejected: the importer's message) |\n|---|---|---|---|\n";
  for (const ConformanceCase& c : cases) {
    if (c.status == Status::kNotCounted) continue;
    const char* r = c.status == Status::kPassed     ? "passed"
                    : c.status == Status::kRejected ? "rejected"
                                                    : "FAILED";
    std::string why = c.detail;
    for (char& ch : why)
      if (ch == '|') ch = '/';
    s += "| `" + c.name + "` | " + c.ops + " | " + r + " | " +
         (why.empty() ? "" : "`" + why + "`") + " |\n";
  }
  return s;
}

}  // namespace at::onnx_test
