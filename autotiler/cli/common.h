// Helpers every subcommand shares: loading a graph (with the --mode override), number
// formatting, aligned text tables.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "ir/graph.h"
#include "ref/weights.h"

namespace at::cli {

class Args;

// The preprocessing of an ONNX model imported on the fly (--frame WxH, --crop X,Y,
// --pixel-scale S; docs/onnx.md); a graph file holds its own.
struct ModelOptions {
  std::string frame, crop, pixel_scale;
};
void add_model_options(Args* a, ModelOptions* o);

// A graph file, or MODEL.onnx imported on the fly with o's preprocessing; for a model *w
// gets its float parameters and *has_weights is set. Returns -1 on success, else the exit
// code (1: a located diagnostic on err; 2: a bad mode or option).
int load_graph_or_model(const std::string& path, const std::string& mode, const ModelOptions& o,
                        Graph* g, ref::WeightSet* w, bool* has_weights, std::ostream& err);

// The input of a fixed16 graph (ref, run): what ref::load_input reads (PGM, .npy, raw int16),
// or an ONNX TensorProto .pb of float32 real values, rounded to the input's frac like a
// float32 .npy. False with "PATH: error: ..." in *err.
bool load_fixed16_input(const Graph& g, const std::string& path, std::vector<int16_t>* x,
                        std::string* err);

// Parses path into *g (MODEL.onnx: imported, without preprocessing); mode, when not empty,
// overrides every accumulating node's mode
// ("per_input_channel" or "int32"). Returns -1 on success, else the exit code, the reason
// printed on err: 1 for a graph error (located diagnostics), 2 for a bad mode name.
int load_graph(const std::string& path, const std::string& mode, Graph* g, std::ostream& err);

// A finite number in [lo, hi] (an option's value); false otherwise, *v untouched.
bool parse_real(const std::string& s, double lo, double hi, double* v);

// 41090560 -> "41,090,560".
std::string grouped(int64_t v);
// Fixed-point notation with `digits` decimals, deterministic across platforms.
std::string fixed(double v, int digits);

// A text table: columns aligned, numbers (cells starting with a digit or '-') right-aligned.
class Table {
 public:
  explicit Table(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void rule() { rows_.push_back({}); }  // a separator line
  void print(std::ostream& os) const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace at::cli
