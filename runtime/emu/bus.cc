#include "bus.h"

#include <algorithm>

namespace gap8emu {
namespace {

const DeviceFactory kFactories[] = {
#define GAP8_DEVICE(id, factory) factory,
#include "address_map.def"
#undef GAP8_DEVICE
};

// Whether row a lies inside row b.
bool inside(const Row& a, const Row& b) {
  return a.base >= b.base && uint64_t(a.base) + a.size <= uint64_t(b.base) + b.size;
}

}  // namespace

void Bus::build(const DeviceEnv& env, uint8_t platforms) {
  size_t n = 0;
  const Row* rows = map_rows(&n);
  std::vector<const Row*> live;
  for (size_t i = 0; i < n; ++i) {
    if (rows[i].platforms & platforms) live.push_back(&rows[i]);
  }
  devs_.clear();
  devs_.resize(static_cast<size_t>(DeviceId::kCount));
  for (const Row* r : live) {
    const size_t d = static_cast<size_t>(r->device);
    if (r->kind == RowKind::kDevice && !devs_[d]) devs_[d] = kFactories[d](env);
  }
  // Elementary intervals between row boundaries, each given its innermost row and window.
  std::vector<uint64_t> cuts;
  for (const Row* r : live) cuts.push_back(r->base), cuts.push_back(uint64_t(r->base) + r->size);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  segs_.clear();
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const Row piece{"",
                    static_cast<uint32_t>(cuts[i]),
                    static_cast<uint32_t>(cuts[i + 1] - cuts[i]),
                    RowKind::kDevice,
                    DeviceId::kCount,
                    0,
                    0,
                    false};
    Segment s;
    s.base = piece.base;
    s.end = static_cast<uint32_t>(cuts[i + 1]);
    for (const Row* r : live) {
      if (!inside(piece, *r)) continue;
      const Row*& slot = r->kind == RowKind::kWindow ? s.window : s.row;
      if (!slot || r->size < slot->size) slot = r;
    }
    if (!s.row && !s.window) continue;
    if (s.row && s.row->kind == RowKind::kDevice) {
      s.dev = device(s.row->device);
      s.mem = dynamic_cast<Memory*>(s.dev);
    }
    segs_.push_back(s);
  }
}

}  // namespace gap8emu
