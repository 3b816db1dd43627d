#include "tiling/cost_model.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace at {

double pool_finish_cycles(const CostTable& t, const ComputeFeatures& f) {
  return t.pool_per_out / 4.0 * f.v[kConvRowFeatures];
}

const CostTable& default_cost_table() {
  static const CostTable table = [] {
    CostTable t;
#include "tiling/cost_table.inc"
    return t;
  }();
  return table;
}

const ConvCoef& conv_coef(const CostTable& t, int k, int stride, int path, int variant, Mode m) {
  const ConvCoef* best = nullptr;
  int best_score = 0;
  for (const ConvCoef& c : t.conv) {
    if (c.mode != m) continue;
    // The general row of the path (k = 0) before a row of another kernel size.
    const int dk = c.k == 0 ? 50 : 100 * std::abs(c.k - k);
    const int score = 1000 * (c.path != path) + 500 * (c.variant != variant) + dk +
                      60 * (c.k != 0 && c.stride != stride);
    if (!best || score < best_score) best = &c, best_score = score;
  }
  if (!best) {
    static const ConvCoef fallback{3, 1, 2, 0, Mode::kPerInputChannel, 100, 1, 4, 1, 0, 0, 0, 0,
                                   0, 0, 0, 0};
    return t.conv.empty() ? fallback : t.conv.front();
  }
  return *best;
}

double dma_engine_cycles(const CostTable& t, int64_t bytes, int64_t lines) {
  return t.dma_per_byte * double(bytes) + t.dma_per_line * double(lines);
}

namespace {
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

std::string cost_table_source(const CostTable& t) {
  std::string s;
  s += "// Cost-model constants, measured on gap8-emu. Regenerate with:\n";
  s += "//   " + t.source + "\n";
  s += "// Included by cost_model.cc inside a function that fills CostTable t.\n";
  s += "t.source = \"" + t.source + "\";\n";
  s += "t.dma_setup = " + num(t.dma_setup) + ";\n";
  s += "t.dma_per_byte = " + num(t.dma_per_byte) + ";\n";
  s += "t.dma_per_line = " + num(t.dma_per_line) + ";\n";
  s += "t.fork = " + num(t.fork) + ";\n";
  s += "t.step = " + num(t.step) + ";\n";
  s += "t.node = " + num(t.node) + ";\n";
  s += "t.conv = {\n";
  for (const ConvCoef& c : t.conv)
    s += "    {" + std::to_string(c.k) + ", " + std::to_string(c.stride) + ", " +
         std::to_string(c.path) + ", " + std::to_string(c.variant) + ", Mode::" +
         (c.mode == Mode::kInt32 ? std::string("kInt32") : std::string("kPerInputChannel")) + ", " +
         num(c.fixed) + ", " + num(c.per_lane) + ", " + num(c.per_out) + ", " + num(c.per_out_cin) +
         ", " + num(c.per_in) + ", " + num(c.per_pooled) + ", " + num(c.per_w) + ", " +
         num(c.per_rem_lane) + ", " + num(c.per_partial) + ", " + num(c.per_call) + ", " +
         num(c.per_setup) + ", " + num(c.per_node) + "},\n";
  s += "};\n";
  s += "t.pool_fixed = " + num(t.pool_fixed) + ";\n";
  s += "t.pool_per_out = " + num(t.pool_per_out) + ";\n";
  s += "t.relu_fixed = " + num(t.relu_fixed) + ";\n";
  s += "t.relu_per_elem = " + num(t.relu_per_elem) + ";\n";
  s += "t.add_fixed = " + num(t.add_fixed) + ";\n";
  s += "t.add_per_elem = " + num(t.add_per_elem) + ";\n";
  s += "t.linear_fixed = " + num(t.linear_fixed) + ";\n";
  s += "t.linear_per_mac = " + num(t.linear_per_mac) + ";\n";
  s += "t.linear_per_out = " + num(t.linear_per_out) + ";\n";
  s += "t.l3_setup = " + num(t.l3_setup) + ";\n";
  s += "t.l3_per_byte = " + num(t.l3_per_byte) + ";\n";
  for (const auto& [op, row] : t.rows) {
    s += "t.rows[\"" + op + "\"] = {";
    for (size_t i = 0; i < row.size(); ++i) s += (i ? ", " : "") + num(row[i]);
    s += "};\n";
  }
  return s;
}

}  // namespace at
