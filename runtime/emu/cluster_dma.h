// The cluster DMA (mchan): transfer ids, command words (v6 on GAP8, v7 on pulp-open), one
// engine serving transfers in order, queue-depth stalls, completion events. View 0 is a
// cluster core's own channel, view 1 the shared one. Bandwidth and latency follow the
// measured figures of GAP8.md (see Timing).
#ifndef GAP8EMU_CLUSTER_DMA_H
#define GAP8EMU_CLUSTER_DMA_H

#include <map>
#include <vector>

#include "device.h"

namespace gap8emu {

constexpr uint32_t kDmaViewShared = 1;

class ClusterDma : public Device {
 public:
  using Device::Device;
  void add_stats(RunStats* s) const override { s->dma_transfers = count_, s->dma_bytes = bytes_; }
  Acc read(Access& a, uint32_t view, uint32_t off, uint32_t* val) override;
  Acc write(Access& a, uint32_t view, uint32_t off, uint32_t val) override;
  void complete(uint32_t serial) override;

 private:
  int alloc_tid();
  void issue(Access& a, bool shared);

  struct Cmd {
    int words = 0;
    uint32_t w[5] = {};
  } cmd_[kClusterCores][2];
  std::vector<int> pending_tid_[kClusterCores];  // allocated by a CMD read, not yet used
  uint32_t allocated_ = 0;
  uint64_t tid_done_[16] = {};
  struct Xfer {
    int tid, core;
    bool shared, to_l1, two_d, event;
    uint32_t len, l1, ext, stride, line;
    uint64_t issue, done;
  };
  std::map<uint32_t, Xfer> xfers_;  // in flight, by serial number
  uint32_t serial_ = 0;
  uint64_t engine_free_ = 0;
  uint64_t count_ = 0, bytes_ = 0;
};

}  // namespace gap8emu

#endif  // GAP8EMU_CLUSTER_DMA_H
