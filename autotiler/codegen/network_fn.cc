#include "codegen/network_fn.h"

#include <algorithm>

#include "codegen/node_emit.h"
#include "ops/op.h"

namespace at {

namespace {

bool has_weights(const NodeKernel& nk) {
  return op_def(nk.kind).has_weights;
}

const mem::WeightStream& stream_of(const mem::MemoryPlan& mp, int n) {
  static const mem::WeightStream kNone;
  return size_t(n) < mp.stream.size() ? mp.stream[size_t(n)] : kNone;
}

bool chunked(const mem::MemoryPlan& mp, int n) {
  return stream_of(mp, n).chunks > 1;
}

const std::string& tensor_macro(const NetworkFnInput& c, const std::string& tensor) {
  return c.tensor_macro[size_t(tensor_index(c.g, tensor))];
}

long long ll(int64_t v) {
  return static_cast<long long>(v);
}

// One uDMA read of a node's parameters.
struct Read {
  std::string dst;  // L2 address expression
  std::string src;  // L3 offset expression
  int64_t bytes;
  std::string what;
};

// Chunked nodes: [chunk 0 -> slot 0, chunk 1 -> slot 1, bias]; others: weights (and bias
// in the same read when laid out alike in L3 and L2) or weights, bias.
std::vector<Read> reads_of(const NetworkFnInput& c, int i) {
  const NodeKernel& nk = c.tp.nodes[size_t(i)].nk;
  const std::string& wm = c.buffer_macro[size_t(c.mp.weight_buffer[size_t(i)])];
  const mem::L3Params& l = c.mp.l3[size_t(i)];
  const std::string W = strf("N%d_L3_W", i), B = strf("N%d_L3_B", i);
  std::vector<Read> r;
  const int64_t bias_at = bias_in_buffer(c.mp, i);
  if (chunked(c.mp, i)) {
    const mem::WeightStream& ws = stream_of(c.mp, i);
    const int64_t slot = bias_at / 2;
    r.push_back({"l2 + " + wm, W, ws.chunk_bytes, "weights chunk 0 -> slot 0"});
    r.push_back({strf("l2 + %s + %lld", wm.c_str(), ll(slot)),
                 strf("%s + %lldu", W.c_str(), ll(ws.chunk_bytes)),
                 std::min(ws.chunk_bytes, l.weights_bytes - ws.chunk_bytes),
                 "weights chunk 1 -> slot 1"});
    if (nk.has_bias)
      r.push_back({strf("l2 + %s + %lld", wm.c_str(), ll(bias_at)), B, l.bias_bytes, "bias"});
    return r;
  }
  if (!nk.has_bias || l.bias_offset - l.weights_offset == bias_at) {
    const int64_t bytes =
        nk.has_bias ? l.bias_offset + l.bias_bytes - l.weights_offset : l.weights_bytes;
    r.push_back({"l2 + " + wm, W, bytes, "weights and bias"});  // the original text
  } else {
    r.push_back({"l2 + " + wm, W, l.weights_bytes, "weights"});
    r.push_back({strf("l2 + %s + %lld", wm.c_str(), ll(bias_at)), B, l.bias_bytes, "bias"});
  }
  return r;
}

// An API call's text as lines: a piece after "\n" that starts with a space continues the
// line before it, any other is a statement of its own.
void lines(CWriter& w, const std::string& text) {
  std::string cur;
  size_t p = 0;
  while (true) {
    const size_t q = text.find('\n', p);
    const std::string piece = text.substr(p, q == std::string::npos ? std::string::npos : q - p);
    if (p == 0 || (!piece.empty() && piece[0] == ' ')) {
      cur += (p == 0 ? "" : "\n") + piece;
    } else {
      w.line(cur);
      cur = piece;
    }
    if (q == std::string::npos) break;
    p = q + 1;
  }
  w.line(cur);
}

void issue(CWriter& w, const NetworkFnInput& c, const std::vector<Read>& r, const char* ids) {
  for (size_t k = 0; k < r.size(); ++k)
    w.line(c.api.l3_read_async(strf("%s[%zu]", ids, k), r[k].dst, r[k].src,
                               strf("%lldu", ll(r[k].bytes))) +
           " /* " + r[k].what + " */");
}

// The paper's sequence: blocking reads, then the layer (the text of the original emitter).
void emit_plain_weights(CWriter& w, const NetworkFnInput& c, int i) {
  for (const Read& r : reads_of(c, i))
    w.line(c.api.l3_read(r.dst, r.src, strf("%lldu", ll(r.bytes))) + " /* " + r.what + " */");
}

bool any_streaming(const mem::MemoryPlan& mp) {
  for (const mem::WeightStream& ws : mp.stream)
    if (ws.prefetched || ws.chunks > 1) return true;
  return false;
}

}  // namespace

std::string run_signature(const std::string& net, const Api& api) {
  const std::string head = "void " + net + "_run(";
  const std::string rest = "uint8_t* l2, " + net + "_layer_fn on_layer, void* user)";
  std::string params = api.run_params();
  if (head.size() + params.size() + rest.size() + 2 > 100 && !params.empty()) {
    params.pop_back();  // the space after the last comma
    return head + params + "\n" + std::string(head.size(), ' ') + rest;
  }
  return head + params + rest;
}

bool plan_has_chunks(const mem::MemoryPlan& mp) {
  for (const mem::WeightStream& ws : mp.stream)
    if (ws.chunks > 1) return true;
  return false;
}

bool check_streaming(const Graph& g, const TilingPlan& tp, const mem::MemoryPlan& mp,
                     std::string* err) {
  for (size_t n = 0; n < g.nodes.size() && n < mp.stream.size(); ++n) {
    const mem::WeightStream& ws = mp.stream[n];
    if (ws.chunks <= 1) continue;
    const NodeKernel& nk = tp.nodes[n].nk;
    const Tiling& t = tp.nodes[n].best;
    const std::string where = "node '" + g.nodes[n].name + "': weights streamed in chunks ";
    const OpDef& d = op_def(nk.kind);
    if (!d.streams_weights) {
      *err = where + "are supported only for ops whose weights stream (conv, linear)";
      return false;
    }
    if (t.wmode == WeightsMode::kResident) {
      *err = where + "but its tiling keeps all weights in L1 (resident)";
      return false;
    }
    // Weight rows: a conv's output channels, a linear layer's outputs.
    const Param* wp = g.nodes[n].weights ? &*g.nodes[n].weights : nullptr;
    const int64_t rows = d.weight_rows(nk.out);
    // int8: the packed bytes of an output channel (its kernel row's layout).
    const int64_t per_out = !wp || rows <= 0 ? int64_t(0)
                            : nk.int8        ? mp.l3[n].weights_bytes / rows
                                             : wp->count / rows * dtype_bytes(wp->dtype);
    if (per_out <= 0 || ws.out_channels_per_chunk <= 0 ||
        ws.out_channels_per_chunk % t.kout_tile != 0 ||
        ws.chunk_bytes != ws.out_channels_per_chunk * per_out ||
        mp.l3[n].weights_bytes != rows * per_out || ws.chunks < 3 ||
        int64_t(ws.chunks - 1) * ws.out_channels_per_chunk >= rows) {
      *err = where + strf("of %d output channels do not hold whole K_out tiles of %d",
                          ws.out_channels_per_chunk, t.kout_tile);
      return false;
    }
  }
  return true;
}

void emit_stream_support(CWriter& w, const mem::MemoryPlan& mp, const Api& api) {
  if (!plan_has_chunks(mp)) return;
  w.comment(
      "Weight streaming: a layer's weights in chunks of output channels, two chunk slots in\n"
      "L2. The FC sets ready = k + 1 once chunk k is in its slot; cluster core 0 sets done = k\n"
      "when it starts the L1 weight fetches of chunk k (those of chunk k - 1 have all ended,\n"
      "so the FC may refill that slot) and counts the cycles it waits for a chunk.");
  w.open_scope("typedef struct");
  w.line("const int16_t* slot[2];");
  w.line("uint32_t ready; /* chunks in L2 */");
  w.line("uint32_t done;  /* chunk core 0 fetches from */");
  w.line("uint32_t wait;  /* cycles core 0 waited for chunks */");
  w.close_scope(" net_stream_t;");
  w.line("static volatile net_stream_t net_stream;");
  w.blank();
  w.comment("Cluster core 0: chunk k's slot, once the chunk is in L2.");
  w.open_scope("static const int16_t* net_chunk(int k)");
  w.line("net_stream.done = (uint32_t)k;");
  w.open_scope("if (net_stream.ready <= (uint32_t)k)");
  w.line(strf("const uint32_t t0 = %s;", api.cycles()));
  w.open_scope("while (net_stream.ready <= (uint32_t)k)");
  w.close_scope();
  w.line(strf("net_stream.wait += %s - t0;", api.cycles()));
  w.close_scope();
  w.line("return net_stream.slot[k & 1];");
  w.close_scope();
  w.blank();
}

void emit_network_fn(CWriter& w, const NetworkFnInput& c) {
  const Graph& g = c.g;
  const std::string& n = c.net;
  const bool streaming = any_streaming(c.mp);
  const bool chunks = plan_has_chunks(c.mp);
  w.comment(
      "The network, following the memory plan: per layer, its weights from L3 into their\n"
      "L2 buffer, then the node kernel on the cluster; one region per layer." +
      std::string(streaming ? "\nWeight streaming: prefetched layers' reads are issued before "
                              "the previous layer runs\n(cur: this layer's reads, pre: the "
                              "next layer's); chunked layers run asynchronously\nwhile the FC "
                              "refills their chunk slots."
                            : ""));
  const Api& api = c.api;
  w.open_scope(run_signature(n, api));
  w.line("net_ctx_t ctx;");
  w.line(strf("%s_layer_stats_t st;", n.c_str()));
  w.line("uint32_t t0, t1;");
  // cur: reads issued at their own layer; pre: reads issued one layer early.
  bool use_cur = false, use_pre = false;
  for (size_t i = 0; i < g.nodes.size(); ++i)
    if (has_weights(c.tp.nodes[i].nk))
      (stream_of(c.mp, int(i)).prefetched ? use_pre : use_cur) = true;
  const std::string l3_id = api.l3_id_type();
  if (streaming && use_cur && use_pre)
    w.line(l3_id + " cur[3], pre[3];");
  else if (streaming && use_cur)
    w.line(l3_id + " cur[3];");
  else if (streaming && use_pre)
    w.line(l3_id + " pre[3];");
  if (chunks) {
    lines(w, api.chunk_var());
    w.line("uint32_t k;");
  }
  api.cluster_vars(w, chunks || (streaming && use_pre));
  if (!use_cur && !use_pre) api.l3_params_unused(w);  // a network without weights
  w.line("ctx.l2 = l2;");
  const size_t steps = g.nodes.size();
  auto node_at = [&](size_t step) {
    return step < c.mp.order.size() ? size_t(c.mp.order[step]) : step;
  };
  for (size_t step = 0; step < steps; ++step) {
    const size_t i = node_at(step);
    const Node& nd = g.nodes[i];
    const NodeKernel& nk = c.tp.nodes[i].nk;
    const mem::WeightStream& ws = stream_of(c.mp, int(i));
    const bool chunk = chunked(c.mp, int(i));
    // The next step's node, when its weights are to be prefetched during this one.
    int next = -1;
    if (step + 1 < steps) {
      const size_t j = node_at(step + 1);
      if (has_weights(c.tp.nodes[j].nk) && stream_of(c.mp, int(j)).prefetched) next = int(j);
    }
    auto prefetch_next = [&]() {
      if (next < 0) return;
      w.comment(strf("Prefetch of layer %d %s's parameters while this layer runs.", next,
                     c_string(g.nodes[size_t(next)].name).c_str()));
      issue(w, c, reads_of(c, next), "pre");
    };
    w.blank();
    w.comment(strf("layer %zu %s: %s", i, c_string(nd.name).c_str(), to_string(nk.kind)));
    // A concat whose inputs are all in their slices already: no kernel to run.
    const bool no_kernel = mem::placed_entirely(c.mp, int(i));
    if (!no_kernel) api.cluster_prepare(w, c.node_fn[i]);
    api.region_begin(w, i, c_string(nd.name));
    w.line(strf("t0 = %s;", api.cycles()));
    if (has_weights(nk)) {
      if (!streaming) {
        emit_plain_weights(w, c, int(i));
      } else {
        const std::vector<Read> r = reads_of(c, int(i));
        const char* ids = ws.prefetched ? "pre" : "cur";
        if (ws.prefetched)
          w.comment("Parameters prefetched during the previous layer: wait for them.");
        else
          issue(w, c, r, "cur");
        for (size_t k = 0; k < r.size(); ++k)
          if (!(chunk && k == 1)) w.line(api.l3_wait(strf("%s[%zu]", ids, k)));
        if (chunk) {
          w.comment(strf("%d chunks of %d output channels; chunk 1 is on its way.", ws.chunks,
                         ws.out_channels_per_chunk));
          w.line(api.chunk_take(ids, 1));
          const std::string& wm = c.buffer_macro[size_t(c.mp.weight_buffer[i])];
          w.line(strf("net_stream.slot[0] = (const int16_t*)(l2 + %s);", wm.c_str()));
          w.line(strf("net_stream.slot[1] = (const int16_t*)(l2 + %s + %lld);", wm.c_str(),
                      ll(bias_in_buffer(c.mp, int(i)) / 2)));
          w.line("net_stream.ready = 1;");
          w.line("net_stream.done = 0;");
          w.line("net_stream.wait = 0;");
        }
      }
    }
    w.line(strf("t1 = %s;", api.cycles()));
    w.line("ctx.dma_stall = 0;");
    w.line("ctx.compute = 0;");
    if (no_kernel) {
      w.comment(
          "No kernel: the producers wrote the inputs into their slices (concat by placement).");
      prefetch_next();
    } else if (!chunk && next < 0) {
      lines(w, api.cluster_call(c.node_fn[i]));
    } else if (!chunk) {
      // The FC issues the next layer's reads while the cluster computes, not before.
      lines(w, api.cluster_call_async(c.node_fn[i]));
      prefetch_next();
      w.line(api.cluster_wait());
    } else {
      const mem::L3Params& l = c.mp.l3[i];
      const std::string& wm = c.buffer_macro[size_t(c.mp.weight_buffer[i])];
      const int64_t slot = bias_in_buffer(c.mp, int(i)) / 2;
      const int64_t last = l.weights_bytes - int64_t(ws.chunks - 1) * ws.chunk_bytes;
      lines(w, api.cluster_call_async(c.node_fn[i]));
      w.comment(
          "While the cluster computes: chunk k arrives, then chunk k + 1 goes into the slot\n"
          "of chunk k - 1 once core 0 has moved on to chunk k.");
      w.open_scope(strf("for (k = 1; k < %du; k++)", ws.chunks));
      w.line(api.chunk_wait());
      w.line("net_stream.ready = k + 1;");
      w.open_scope(strf("if (k + 1 < %du)", ws.chunks));
      w.open_scope("while (net_stream.done < k)");
      w.close_scope();
      // The last chunk may be shorter.
      const std::string size =
          last == ws.chunk_bytes
              ? strf("%lldu", ll(last))
              : strf("k + 2 == %du ? %lldu : %lldu", ws.chunks, ll(last), ll(ws.chunk_bytes));
      lines(w, api.chunk_refill(strf("l2 + %s + ((k + 1) & 1) * %lldu", wm.c_str(), ll(slot)),
                                strf("N%zu_L3_W + (k + 1) * %lldu", i, ll(ws.chunk_bytes)), size));
      w.close_scope();
      w.close_scope();
      prefetch_next();
      w.line(api.cluster_wait());
    }
    w.line(strf("st.cycles = %s - t0;", api.cycles()));
    api.region_end(w, i);
    w.line(chunk ? "st.l3 = t1 - t0 + net_stream.wait;" : "st.l3 = t1 - t0;");
    w.line("st.dma_stall = ctx.dma_stall;");
    w.line("st.compute = ctx.compute;");
    w.line(strf("if (on_layer) on_layer(%zu, (const %s*)(l2 + %s), %lldu, &st, user);", i,
                nk.int8 ? "void" : "int16_t", tensor_macro(c, nd.output).c_str(),
                ll(g.tensor(nd.output)->shape.elems())));
  }
  w.close_scope();
}

}  // namespace at
