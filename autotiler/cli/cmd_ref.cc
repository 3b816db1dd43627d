// autotiler ref GRAPH [--weights DIR] [--input FILE] ...: the bit-exact reference run.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <system_error>

#include "cli/args.h"
#include "cli/common.h"
#include "codegen/c_writer.h"
#include "data/npy.h"
#include "front/onnx/tensor.h"
#include "json/json.h"
#include "ops/op.h"
#include "quant/calibration.h"
#include "quant/calibration_set.h"
#include "ref/executor.h"
#include "ref/float_ref.h"
#include "ref/input.h"
#include "ref/int8_executor.h"
#include "ref/ops.h"
#include "ref/save_outputs.h"
#include "ref/weights.h"

namespace at::cli {
namespace {

constexpr size_t kMaxPrinted = 16;  // network outputs up to this size are printed in full

// The modes of the accumulating nodes: one name, or "mixed".
std::string graph_mode(const Graph& g) {
  std::string m;
  for (const Node& n : g.nodes) {
    if (const OpDef* d = body_def(n); !d || !d->has_weights) continue;
    const std::string s = to_string(n.mode);
    if (m.empty())
      m = s;
    else if (m != s)
      return "mixed";
  }
  return m.empty() ? "none" : m;
}

// How the input is named in the printed header: "synthetic (seed N)" or "file".
std::string input_text(const std::string& input, int64_t seed) {
  return input.empty() ? "synthetic (seed " + std::to_string(seed) + ")" : "file";
}

// The fields every --json object starts with: the graph, the arithmetic (key: its value),
// the input and its seed.
at::json::Value json_head(const Graph& g, const char* key, const std::string& value,
                          const std::string& input, int64_t seed) {
  at::json::Value j;
  j["graph"] = g.name;
  j[key] = value;
  j["input"] = input.empty() ? "synthetic" : "file";
  if (input.empty()) j["seed"] = seed;
  return j;
}

// The --json of a float32 or int8 run: the head, then every output's shape and what
// `fill` adds to it.
std::string outputs_json(const Graph& g, const char* dtype, const std::string& input, int64_t seed,
                         const std::function<void(const std::string&, at::json::Value*)>& fill) {
  at::json::Value j = json_head(g, "dtype", dtype, input, seed);
  at::json::Value& outputs = j["outputs"] = at::json::Value::object();
  for (const std::string& o : g.outputs) {
    at::json::Value& v = outputs[o] = at::json::Value::object();
    v["shape"] = to_string(g.tensor(o)->shape);
    fill(o, &v);
  }
  return at::json::dump(j, 9);
}

bool dump(const Graph& g, const ref::RefResult& r, const std::string& dir, std::ostream& err) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    err << dir << ": error: cannot create the dump folder" << (ec ? ": " + ec.message() : "")
        << "\n";
    return false;
  }
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const std::string path =
        dir + "/" + std::to_string(i) + "_" + ref::file_stem(g.nodes[i].output) + ".raw";
    std::ofstream f(path, std::ios::binary);
    for (int16_t v : r.outputs[i]) {
      const char b[2] = {char(uint16_t(v) & 0xff), char(uint16_t(v) >> 8)};
      f.write(b, 2);
    }
    if (!f) {
      err << path << ": error: cannot write the output\n";
      return false;
    }
  }
  return true;
}

// A float32 graph: the float reference (ONNX semantics) on a .npy or PGM input.
// w: the parameters when already loaded (an ONNX model imported on the fly), else nullptr.
int ref_float(const Graph& g, const ref::WeightSet* pre, const std::string& weights,
              const std::string& input, int64_t seed, const std::string& save_dir, bool json,
              std::ostream& out, std::ostream& err) {
  ref::WeightSet w;
  std::string e;
  if (pre) {
    w = *pre;
  } else if (!ref::load_weights(g, weights, &w, &e)) {
    err << e;
    return 1;
  }
  std::vector<float> x;
  onnx_in::Dense pb;
  if (input.empty()) {
    x = ref::synthetic_input_real(g, uint32_t(seed));
  } else if (input.size() > 3 && input.compare(input.size() - 3, 3, ".pb") == 0) {
    // An ONNX TensorProto (the conformance suite's input_*.pb), in the model's units.
    if (!onnx_in::read_tensor_file(input, &pb, &e)) {
      err << e;
      return 1;
    }
    if (!pb.is_float || pb.count() != g.tensor(g.input.tensor)->shape.elems()) {
      err << input << ": error: a tensor of " << pb.count() << " "
          << (pb.is_float ? "float" : "integer") << " values; the input " << g.input.tensor
          << " needs " << g.tensor(g.input.tensor)->shape.elems() << " float values\n";
      return 1;
    }
    x = pb.f;
  } else if (!ref::load_input_real(g, input, &x, &e)) {
    err << e;
    return 1;
  }
  std::vector<std::vector<float>> r;
  if (!ref::run_float_real(g, w, x, &r, &e)) {
    err << e;
    return 1;
  }
  auto value = [&](const std::string& name) {
    const int p = g.producer(name);
    return p < 0 ? x : r[size_t(p)];
  };
  if (!save_dir.empty() && !ref::save_outputs(
                               g, save_dir,
                               [&](const std::string& name) {
                                 return ref::OutputData{value(name), {}};
                               },
                               &e)) {
    err << e;
    return 1;
  }
  if (json) {
    out << outputs_json(g, "float32", input, seed, [&](const std::string& o, at::json::Value* v) {
      (*v)["values"] = value(o);
    });
    return 0;
  }
  out << "graph " << g.name << ", float32, input " << input_text(input, seed) << "\n\n";
  Table t({"id", "name", "output", "shape", "min", "max", "mean"});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Tensor& ot = *g.tensor(g.nodes[i].output);
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (float v : r[i]) {
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
      sum += v;
    }
    t.row({std::to_string(i), g.nodes[i].name, ot.name, to_string(ot.shape), fixed(lo, 6),
           fixed(hi, 6), fixed(r[i].empty() ? 0.0 : sum / double(r[i].size()), 6)});
  }
  t.print(out);
  out << "\noutputs:\n";
  for (const std::string& o : g.outputs) {
    const std::vector<float> v = value(o);
    out << "  " << o << " (" << to_string(g.tensor(o)->shape) << ", float32):";
    if (v.size() > kMaxPrinted) {
      out << " " << v.size() << " values\n";
      continue;
    }
    for (float y : v) out << " " << strf("%.9g", double(y));
    out << "\n";
  }
  return 0;
}

// An int8 graph: the integer reference (docs/arithmetic.md, "int8 arithmetic") on an image
// (its pixels as they are), a .npy of real values (quantised at the input's scale) or of the
// input's raw int8/uint8 values; outputs dequantised, raw values beside them with --save.
int ref_int8(const Graph& g, const std::string& weights, const std::string& input, int64_t seed,
             const std::string& save_dir, bool json, std::ostream& out, std::ostream& err) {
  ref::WeightSet w;
  std::string e;
  if (!ref::load_weights(g, weights, &w, &e)) {
    err << e;
    return 1;
  }
  const Tensor& it = *g.tensor(g.input.tensor);
  const bool u = it.dtype == DType::kUint8;
  std::vector<int32_t> x;
  if (input.empty()) {
    for (int16_t v :
         ref::synthetic_values(uint32_t(seed), u ? 0 : -128, u ? 255 : 127, it.shape.elems()))
      x.push_back(v);
  } else if (quant::is_npy_path(input)) {
    npy::Array a;
    if (!npy::read_file(input, &a, &e)) {
      err << e;
      return 1;
    }
    const bool raw = a.type == (u ? npy::Type::kUint8 : npy::Type::kInt8);
    if ((!raw && a.type != npy::Type::kFloat32) || a.count() != it.shape.elems()) {
      err << input << ": error: expected " << it.shape.elems() << " float32 (real) or "
          << to_string(it.dtype) << " (raw) values of the input " << to_string(it.shape)
          << ", the file has " << a.count() << " " << npy::to_string(a.type) << "\n";
      return 1;
    }
    if (raw && u)
      for (uint8_t v : a.u8()) x.push_back(v);
    else if (raw)
      for (int8_t v : a.i8()) x.push_back(v);
    else
      x = ref::quantize_input(a.f32(), it);
  } else {
    quant::CalibInput ci;
    if (!quant::load_calibration_input(g, input, &ci, &e)) {
      err << e;
      return 1;
    }
    if (!u) {
      err << input << ": error: an image feeds a uint8 input; " << it.name << " is "
          << to_string(it.dtype) << "\n";
      return 1;
    }
    x.assign(ci.pixels.begin(), ci.pixels.end());
  }
  ref::Int8Result r;
  if (!ref::run_int8(g, w, x, &r, &e)) {
    err << e;
    return 1;
  }
  auto raw = [&](const std::string& name) -> const std::vector<int32_t>* {
    const int p = g.producer(name);
    return p < 0 ? &x : &r.outputs[size_t(p)];
  };
  auto real = [&](const std::string& name) { return ref::dequantize(*raw(name), *g.tensor(name)); };
  if (!save_dir.empty() && !ref::save_outputs(
                               g, save_dir,
                               [&](const std::string& name) {
                                 return ref::OutputData{real(name), *raw(name)};
                               },
                               &e)) {
    err << e;
    return 1;
  }
  if (json) {
    out << outputs_json(g, "int8", input, seed, [&](const std::string& o, at::json::Value* v) {
      (*v)["dtype"] = to_string(g.tensor(o)->dtype);
      (*v)["scale"] = g.tensor(o)->scale;
      (*v)["raw"] = *raw(o);
      (*v)["values"] = real(o);
    });
    return 0;
  }
  out << "graph " << g.name << ", int8, input " << input_text(input, seed) << "\n\n";
  Table t({"id", "name", "output", "shape", "type", "scale", "min", "max"});
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Tensor& ot = *g.tensor(g.nodes[i].output);
    int32_t lo = INT32_MAX, hi = INT32_MIN;
    for (int32_t v : r.outputs[i]) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    t.row({std::to_string(i), g.nodes[i].name, ot.name, to_string(ot.shape), to_string(ot.dtype),
           strf("%.9g", double(ot.scale)), std::to_string(lo), std::to_string(hi)});
  }
  t.print(out);
  out << "\noutputs (dequantised: scale * raw):\n";
  for (const std::string& o : g.outputs) {
    const std::vector<float> v = real(o);
    out << "  " << o << " (" << to_string(g.tensor(o)->shape) << ", "
        << to_string(g.tensor(o)->dtype) << "):";
    if (v.size() > kMaxPrinted) {
      out << " " << v.size() << " values\n";
      continue;
    }
    for (size_t k = 0; k < v.size(); ++k)
      out << " " << strf("%.9g", double(v[k])) << " (" << (*raw(o))[k] << ")";
    out << "\n";
  }
  return 0;
}

}  // namespace

int cmd_ref(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("ref",
         "Runs a graph with the reference executor (bit-exact fixed point, each node in its\n"
         "arithmetic mode) and prints every layer's checksum (the sum of its output's uint16\n"
         "values) and the network outputs. With --float it also runs the graph in float and\n"
         "prints the quantisation error of each layer, fixed vs float.");
  std::string graph, weights, input, mode, dump_dir, save_dir;
  int64_t seed = 1;
  bool json = false, fl = false;
  ModelOptions mo;
  a.positional("GRAPH", "graph file (docs/graph-format.md) or ONNX model (MODEL.onnx)", &graph);
  a.option("--weights", "DIR", "directory the graph's weight files are read from", &weights);
  a.option("--input", "FILE",
           "input: a P5 PGM frame, a .npy tensor (float32 real values; int16 raw for fixed16), "
           "an ONNX TensorProto .pb (float32 values) or a raw little-endian int16 tensor",
           &input);
  add_model_options(&a, &mo);
  a.option_int("--seed", "N", "seed of the synthetic input used without --input (default 1)", 0,
               UINT32_MAX, &seed);
  a.option("--mode", "MODE", "override the arithmetic mode: per_input_channel or int32", &mode);
  a.flag("--float", "also run in float and print the per-layer quantisation error", &fl);
  a.option("--dump", "DIR", "write each layer's output to DIR/<id>_<tensor>.raw (int16 LE)",
           &dump_dir);
  a.option("--save", "DIR",
           "write each graph output to DIR/<output>.npy (float32 real values; a fixed16 graph's "
           "int16 values also to DIR/<output>.raw.npy)",
           &save_dir);
  a.flag("--json", "print JSON instead of tables", &json);
  a.epilog(
      "example:\n"
      "  autotiler ref graphs/dronet.yaml --weights ../shared/pulp-dronet-v1/weights \\\n"
      "      --input ../shared/pulp-dronet-v1/frame_22.pgm --float\n");
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (a.given("--seed") && !input.empty()) {
    err << "autotiler ref: --seed is for the synthetic input; it cannot go with --input\n";
    return 2;
  }
  Graph g;
  ref::WeightSet model_w;
  bool has_w = false;
  if (int rc = load_graph_or_model(graph, mode, mo, &g, &model_w, &has_w, err); rc >= 0) return rc;
  if (has_w && !weights.empty()) {
    err << "autotiler ref: --weights is for graph files; an ONNX model holds its weights\n";
    return 2;
  }
  if (g.tensor(g.input.tensor)->dtype == DType::kFloat32) {
    if (fl || !dump_dir.empty()) {
      err << "autotiler ref: --float and --dump are for fixed16 graphs; " << graph
          << " is float32\n";
      return 2;
    }
    return ref_float(g, has_w ? &model_w : nullptr, weights, input, seed, save_dir, json, out, err);
  }
  if (ref::is_int8_graph(g)) {
    if (fl || !dump_dir.empty()) {
      err << "autotiler ref: --float and --dump are for fixed16 graphs; " << graph << " is int8\n";
      return 2;
    }
    return ref_int8(g, weights, input, seed, save_dir, json, out, err);
  }
  ref::WeightSet w;
  std::string e;
  if (!ref::load_weights(g, weights, &w, &e)) {
    err << e;
    return 1;
  }
  std::vector<int16_t> x;
  if (input.empty())
    x = ref::synthetic_input(g, uint32_t(seed));
  else if (!load_fixed16_input(g, input, &x, &e)) {
    err << e;
    return 1;
  }
  ref::RefResult r;
  if (!ref::run_reference(g, w, x, &r, &e)) {
    err << e;
    return 1;
  }
  std::vector<ref::LayerError> qe, ql;  // end to end; each layer alone
  if (fl) {
    std::vector<std::vector<float>> fo, fa;
    if (!ref::run_float(g, w, x, &fo, &e) || !ref::run_float_layerwise(g, w, x, r, &fa, &e)) {
      err << e;
      return 1;
    }
    qe = ref::quantisation_error(g, r, fo);
    ql = ref::quantisation_error(g, r, fa);
  }
  if (!dump_dir.empty() && !dump(g, r, dump_dir, err)) return 1;
  auto fixed_value = [&](const std::string& name) -> const std::vector<int16_t>* {
    const int p = g.producer(name);
    return p < 0 ? &x : &r.outputs[size_t(p)];
  };
  if (!save_dir.empty() && !ref::save_outputs(
                               g, save_dir,
                               [&](const std::string& name) {
                                 return ref::fixed16_output(*g.tensor(name), *fixed_value(name));
                               },
                               &e)) {
    err << e;
    return 1;
  }

  const std::string input_desc = input_text(input, seed);
  if (json) {  // the flag (the library is at::json)
    at::json::Value j = json_head(g, "mode", graph_mode(g), input, seed);
    at::json::Value& layers = j["layers"] = at::json::Value::array();
    for (size_t i = 0; i < g.nodes.size(); ++i) {
      at::json::Value& l = layers.emplace_back();
      l["id"] = i;
      l["name"] = g.nodes[i].name;
      l["output"] = g.tensor(g.nodes[i].output)->name;
      l["checksum"] = r.checksums[i];
      if (fl) {
        for (int pass = 0; pass < 2; ++pass) {
          const ref::LayerError& le = (pass ? ql : qe)[i];
          l[pass ? "error_layer" : "error_end_to_end"] = {{"max_lsb", le.max_abs_lsb},
                                                          {"rms_lsb", le.rms_lsb},
                                                          {"max", le.max_abs},
                                                          {"rms", le.rms}};
        }
      }
    }
    at::json::Value& outputs = j["outputs"] = at::json::Value::object();
    for (const std::string& o : g.outputs) {
      const int p = g.producer(o);
      outputs[o] = {{"frac", g.tensor(o)->frac}, {"values", p < 0 ? x : r.outputs[size_t(p)]}};
    }
    out << at::json::dump(j, 9);
    return 0;
  }

  out << "graph " << g.name << ", mode " << graph_mode(g) << ", input " << input_desc << "\n\n";
  std::vector<std::string> head = {"id", "name", "output", "shape", "checksum"};
  if (fl)
    for (const char* h : {"e2e max LSB", "e2e rms LSB", "e2e max", "e2e rms", "layer max LSB",
                          "layer rms LSB", "layer max", "layer rms"})
      head.push_back(h);
  Table t(head);
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Tensor& ot = *g.tensor(g.nodes[i].output);
    std::vector<std::string> row = {std::to_string(i), g.nodes[i].name, ot.name,
                                    to_string(ot.shape), std::to_string(r.checksums[i])};
    if (fl) {
      for (const ref::LayerError* le : {&qe[i], &ql[i]}) {
        row.push_back(fixed(le->max_abs_lsb, 1));
        row.push_back(fixed(le->rms_lsb, 2));
        row.push_back(fixed(le->max_abs, 5));
        row.push_back(fixed(le->rms, 5));
      }
    }
    t.row(row);
  }
  t.print(out);
  if (fl)
    out << "\nerror = |fixed - float| of the output, in LSBs of its Q format and in real "
           "units;\ne2e: the whole graph in float; layer: this layer alone in float on its "
           "fixed-point inputs\n";
  out << "\noutputs:\n";
  for (const std::string& o : g.outputs) {
    const Tensor& ot = *g.tensor(o);
    const int p = g.producer(o);
    const std::vector<int16_t>& v = p < 0 ? x : r.outputs[size_t(p)];
    out << "  " << o << " (" << to_string(ot.shape) << ", Q" << ot.frac << "):";
    if (v.size() > kMaxPrinted) {
      out << " " << v.size() << " values, checksum " << ref::checksum(v) << "\n";
      continue;
    }
    for (int16_t y : v) out << " " << y << " (" << fixed(std::ldexp(double(y), -ot.frac), 6) << ")";
    out << "\n";
  }
  return 0;
}

}  // namespace at::cli
