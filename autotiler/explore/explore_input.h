// What the design-space exploration works on: per-layer figures of one network (from the
// compile flow or from a JSON file), an optional L2 plan, and the user's requirements.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace at::explore {

// Power-model activity class of a layer's cluster phase (see power_model.h). The names are
// the values of "kind" in the JSON input.
#define AT_EXPLORE_KINDS(X)                                                \
  X(kConv, "conv", "convolution with a k>1 window (with fused ReLU/pool)") \
  X(kConv1x1, "conv1x1", "pointwise (1x1) convolution")                    \
  X(kEltwise, "eltwise", "element-wise layer: ReLU, add, add+ReLU")        \
  X(kLinear, "linear", "fully connected layer")

enum class LayerKind {
#define AT_X(id, name, doc) id,
  AT_EXPLORE_KINDS(AT_X)
#undef AT_X
      kCount
};
constexpr int kNumLayerKinds = static_cast<int>(LayerKind::kCount);
const char* layer_kind_name(LayerKind k);
bool layer_kind_from_name(const std::string& name, LayerKind* out);

// Data type of a layer's arithmetic and the cluster's MAC peak with it (8 cores, one SIMD
// dot product per cycle each: pv.sdotsp.h does 2 MACs on 16-bit halves, pv.sdotsp.b and
// pv.sdotusp.b 4 on bytes). The names are the values of "dtype" in the JSON input and the
// tensor types of a graph (docs/graph-format.md).
#define AT_EXPLORE_DTYPES(X)                 \
  X("fixed16", 16, "Fixed16, pv.sdotsp.h")   \
  X("int8", 32, "signed 8-bit, pv.sdotsp.b") \
  X("uint8", 32, "unsigned 8-bit input, pv.sdotusp.b")
bool layer_dtype_known(const std::string& dtype);
// 16 for "fixed16", 32 for "int8" and "uint8"; 16 for an unknown name.
double cluster_peak_mac_per_cycle(const std::string& dtype);

// One tiling the tiler considered for a node kernel.
struct TilingCandidate {
  std::string scheme;            // e.g. "spatial" or "feature-wise"
  std::string tiles;             // tile sizes as text, e.g. "H_out 10, K_in 32, K_out 32"
  int64_t l1_bytes = 0;          // L1 bytes of all its buffers
  int64_t predicted_cycles = 0;  // cost model
  bool chosen = false;
};

// Figures of one layer (node kernel). Cycles are in the clock of the domain that spends
// them: cluster cycles at the cluster clock, FC cycles at the FC clock, L3 cycles at the
// clock l3_clock_mhz says (see frame_model.h).
struct LayerFigures {
  std::string name;
  LayerKind kind = LayerKind::kConv;
  std::string dtype = "fixed16";  // the layer's output tensor type (AT_EXPLORE_DTYPES)
  int64_t macs = 0;
  int64_t cluster_cycles = 0;     // emulated (or measured) cycles of the cluster phase
  int64_t predicted_cycles = -1;  // the tiler's cost model; -1 if unknown
  int64_t fc_cycles = 0;          // FC-only work outside the cluster phase
  int64_t l3_bytes = 0;           // bytes moved L3 -> L2 for this layer (weights)
  int64_t l3_cycles = 0;          // cycles of those transfers, at l3_clock_mhz
  double l3_clock_mhz = 0;        // 0: the HyperBus clock, f_fc / 2 at each operating point
                                  // (the paper's board); > 0: a fixed clock, the L3 time
                                  // then does not depend on the operating point
  int64_t dma_stall_cycles = 0;   // cluster cycles spent waiting for L2<->L1 DMA
  std::string tiling;             // chosen scheme and tiles, as text
  std::vector<TilingCandidate> candidates;
  double paper_power_mw = std::numeric_limits<double>::quiet_NaN();  // reference, if known
  double paper_time_ms = std::numeric_limits<double>::quiet_NaN();
};

struct L2Buffer {
  std::string name;
  std::string stack;  // allocation stack (or "offset" for an offset planner)
  int64_t offset = 0;
  int64_t bytes = 0;
  int first = 0;  // first and last layer index that use the buffer
  int last = 0;
};

struct L2Plan {
  std::string strategy;
  struct Stack {
    std::string name;
    int64_t peak_bytes = 0;
  };
  std::vector<Stack> stacks;
  std::vector<L2Buffer> buffers;
};

struct ExploreInput {
  std::string graph_name;
  std::string source;  // where the figures come from, shown in the report
  std::vector<LayerFigures> layers;
  bool has_l2_plan = false;
  L2Plan l2_plan;
};

// The user's requirements. A non-positive min_fps or max_power_mw means "no constraint".
struct ExploreOptions {
  double min_fps = 0;
  bool min_fps_from_closed_loop = false;  // min_fps := the closed loop's minimum frame rate
                                          // to stop within the range at speed_mps
  double max_power_mw = 0;
  double speed_mps = 4.0;        // flight speed for the closed-loop check
  double free_distance_m = 4.0;  // free distance in front of the drone
  double detect_range_m = 0;     // distance at which the network sees the obstacle; 0: = free
  double freq_step_mhz = 25.0;   // grid step of the operating points
  std::string urdf_text;         // the drone description (contents, not a path)
  std::string urdf_name = "crazyflie2.urdf";
};

// Reads the --from-json format (docs/explore.md). Errors: "file:line:col: error: msg".
bool parse_explore_json(const std::string& text, const std::string& file_name, ExploreInput* out,
                        std::string* err);

// "fixed16", "int8", "uint8+int8": the distinct dtypes of the layers in first-seen order.
std::string network_dtype(const std::vector<LayerFigures>& layers);

}  // namespace at::explore
