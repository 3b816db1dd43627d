#include "explore/paper_figures.h"

#include <cmath>

#include "explore/frame_model.h"

namespace at::explore {

const std::vector<PaperLayer>& paper_layers() {
  // name, kind, MACs, L3 bytes, time ms, L3 ms, power mW (DRONET.md; the paper's Table).
  static const std::vector<PaperLayer> kTable = {
      {"conv1+pool", LayerKind::kConv, 8000000, 1664, 22.6, 0.1, 47.1},
      {"relu1", LayerKind::kEltwise, 0, 0, 0.9, 0.0, 24.8},
      {"conv2+relu", LayerKind::kConv, 5760000, 18496, 17.3, 0.6, 38.7},
      {"conv3", LayerKind::kConv, 5760000, 18496, 14.3, 0.6, 38.0},
      {"conv4", LayerKind::kConv1x1, 640000, 2112, 7.3, 0.1, 43.6},
      {"add1", LayerKind::kEltwise, 0, 0, 0.3, 0.0, 38.9},
      {"relu2", LayerKind::kEltwise, 0, 0, 0.2, 0.0, 27.6},
      {"conv5+relu", LayerKind::kConv, 3115008, 36992, 9.3, 1.2, 37.7},
      {"conv6", LayerKind::kConv, 6230016, 73856, 17.0, 2.4, 34.8},
      {"conv7", LayerKind::kConv1x1, 346112, 4224, 4.2, 0.2, 32.7},
      {"add2", LayerKind::kEltwise, 0, 0, 0.3, 0.0, 24.3},
      {"relu3", LayerKind::kEltwise, 0, 0, 0.3, 0.0, 20.5},
      {"conv8+relu", LayerKind::kConv, 3612672, 147712, 13.0, 4.7, 33.1},
      {"conv9", LayerKind::kConv, 7225344, 295168, 24.8, 9.4, 31.9},
      {"conv10", LayerKind::kConv1x1, 401408, 16640, 5.4, 0.5, 41.9},
      {"add3+relu", LayerKind::kEltwise, 0, 0, 0.3, 0.0, 24.4},
      {"fc1", LayerKind::kLinear, 6272, 12546, 0.1, 0.4, 13.0},
      {"fc2", LayerKind::kLinear, 6272, 12546, 0.1, 0.4, 13.0},
  };
  return kTable;
}

const std::vector<PaperOperatingPoint>& paper_operating_points() {
  static const std::vector<PaperOperatingPoint> kTable = {
      {"energy-efficient", 1.0, 50, 100, 6.0, 45.0, 64.0},
      {"fastest", 1.2, 250, 250, 18.0, 272.0, 284.0},
  };
  return kTable;
}

std::vector<LayerFigures> paper_layer_figures() {
  std::vector<LayerFigures> out;
  const double hyper_mhz = hyperbus_mhz(kPaperLayerFcMhz);
  for (const PaperLayer& p : paper_layers()) {
    LayerFigures l;
    l.name = p.name;
    l.kind = p.kind;
    l.macs = p.macs;
    l.cluster_cycles = std::llround(p.time_ms * kPaperLayerClMhz * 1e3);
    l.l3_bytes = p.l3_bytes;
    l.l3_cycles = std::llround(p.l3_ms * hyper_mhz * 1e3);
    l.paper_power_mw = p.power_mw;
    l.paper_time_ms = p.time_ms;
    out.push_back(l);
  }
  return out;
}

}  // namespace at::explore
