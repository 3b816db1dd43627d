#include "memory/weight_streaming.h"

#include "ops/op.h"

namespace at::mem {

namespace {

int64_t round_up(int64_t v, int64_t a) {
  return (v + a - 1) / a * a;
}

std::string bytes(int64_t v) {
  return std::to_string(v) + " B";
}

// Weight rows of a node (what chunks hold whole): a conv's output channels; a linear
// layer's output values.
int64_t out_channels(const Graph& g, const Node& nd) {
  const Tensor* t = g.tensor(nd.output);
  if (!t) return 1;
  const OpDef* d = body_def(nd);
  return d ? d->weight_rows(t->shape) : t->shape.c;
}

void chunk(const Graph& g, const PlanOptions& opt, MemoryPlan* mp) {
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& nd = g.nodes[i];
    WeightStream& ws = mp->stream[i];
    const int wb = mp->weight_buffer[i];
    if (wb < 0 || !nd.weights) continue;
    const int64_t wbytes = param_bytes(opt, int(i), nd, false);
    const int64_t outs = out_channels(g, nd);
    if (wbytes <= opt.weight_chunk_bytes) {
      ws.reason = "weights " + bytes(wbytes) + " within the chunk limit " +
                  bytes(opt.weight_chunk_bytes) + ": one buffer";
      continue;
    }
    if (outs <= 1 || wbytes % outs != 0) {
      ws.reason = "weights " + bytes(wbytes) +
                  " over the chunk limit but one output channel: "
                  "one buffer";
      continue;
    }
    if (i < opt.out_channel_tile.size() && opt.out_channel_tile[i] < 0) {
      ws.reason = "weights " + bytes(wbytes) +
                  " over the chunk limit, but the tiling reads them all at once: one buffer";
      continue;
    }
    const int64_t per_out = wbytes / outs;
    int64_t tile = 1;
    if (i < opt.out_channel_tile.size() && opt.out_channel_tile[i] > 0)
      tile = opt.out_channel_tile[i];
    const int64_t k = chunk_rows(per_out, tile, opt.weight_chunk_bytes);
    std::string why;
    if (per_out * tile > opt.weight_chunk_bytes)
      why = " (one output-channel tile of " + std::to_string(tile) + " exceeds the limit)";
    if (2 * k >= outs) {
      ws.reason = "weights " + bytes(wbytes) + " over the chunk limit, but two chunk slots of " +
                  std::to_string(k) + " channels would hold them all: one buffer";
      continue;
    }
    ws.chunks = int((outs + k - 1) / k);
    ws.out_channels_per_chunk = int(k);
    ws.chunk_bytes = k * per_out;
    const int64_t bias = mp->buffers[wb].size - round_up(wbytes, opt.align);
    mp->buffers[wb].size = 2 * round_up(ws.chunk_bytes, opt.align) + bias;
    mp->bias_offset_in_buffer[i] = 2 * round_up(ws.chunk_bytes, opt.align);
    ws.reason = "weights " + bytes(wbytes) + " over the chunk limit " +
                bytes(opt.weight_chunk_bytes) + ": " + std::to_string(ws.chunks) + " chunks of " +
                std::to_string(k) + " output channels (" + bytes(ws.chunk_bytes) +
                "), two slots in L2" + why;
  }
}

}  // namespace

int64_t chunk_rows(int64_t row_bytes, int64_t tile, int64_t limit) {
  const int64_t k = limit / (row_bytes * tile) * tile;
  return k < tile ? tile : k;
}

bool stream_weights(const Graph& g, const PlanOptions& opt, const Planner& planner, MemoryPlan* mp,
                    std::string* err) {
  if (opt.weight_chunk_bytes > 0) chunk(g, opt, mp);
  Plan cur;
  // Plan without a capacity first: prefetch decisions need the unconstrained peak.
  if (!planner.plan(mp->buffers, 0, &cur, err)) return false;
  if (opt.prefetch_weights) {
    const int64_t room = opt.l2_capacity > 0 ? opt.l2_capacity : cur.peak;
    const std::string room_text = opt.l2_capacity > 0 ? "the capacity " + bytes(room)
                                                      : "the peak without prefetch " + bytes(room);
    for (size_t s = 0; s < mp->order.size(); ++s) {
      const int i = mp->order[s];
      const int wb = mp->weight_buffer[i];
      if (wb < 0) continue;
      WeightStream& ws = mp->stream[i];
      const std::string prev = ws.reason.empty() ? "" : ws.reason + "; ";
      if (s == 0) {
        ws.reason = prev + "not prefetched: first step, nothing to overlap with";
        continue;
      }
      mp->buffers[wb].first = int(s) - 1;
      Plan trial;
      std::string e;
      const bool ok = planner.plan(mp->buffers, 0, &trial, &e);
      const std::string during = g.nodes[mp->order[s - 1]].name;
      if (ok && trial.peak <= room) {
        cur = trial;
        ws.prefetched = true;
        ws.reason = prev + "prefetched during " + during + ": peak " + bytes(trial.peak) +
                    " within " + room_text;
      } else {
        mp->buffers[wb].first = int(s);
        ws.reason =
            prev + "not prefetched: peak would be " + bytes(trial.peak) + ", over " + room_text;
      }
    }
  }
  mp->plan = cur;
  return true;  // plan_memory checks the capacity once the order is chosen
}

}  // namespace at::mem
