// describe() and describe_json(): the plan as a per-step table and as JSON.
#include <cstdarg>
#include <cstdio>

#include "memory/memory_plan.h"

namespace at::mem {

namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

std::string kb(int64_t b) {
  return fmt("%.1f KB", double(b) / 1024.0);
}

std::string node_at(const Graph& g, const MemoryPlan& p, int step) {
  if (step < 0 || step >= int(p.order.size())) return "-";
  const int i = p.order[step];
  return i >= 0 && i < int(g.nodes.size()) ? g.nodes[i].name : "?";
}

std::string json_str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      o += fmt("\\u%04x", c);
    } else {
      o += c;
    }
  }
  return o + "\"";
}

}  // namespace

std::string describe(const Graph& g, const MemoryPlan& p) {
  const Plan& pl = p.plan;
  const bool stacks = planner_uses_stacks(pl.planner);
  std::string o;
  o += fmt("L2 plan (%s): peak %lld B (%s), lower bound %lld B, efficiency %.1f%%\n",
           pl.planner.c_str(), (long long)pl.peak, kb(pl.peak).c_str(), (long long)pl.lower_bound,
           100.0 * pl.efficiency());
  if (stacks)
    o += fmt("stack 0: %lld B at offset 0; stack 1: %lld B at offset %lld\n",
             (long long)pl.stack_peak[0], (long long)pl.stack_peak[1], (long long)pl.stack_peak[0]);
  o += "search: " + pl.note + (pl.optimal ? " (optimal)" : " (not proven optimal)") + "\n";
  o += "\nbuffers:\n";
  o += fmt("  %3s  %-24s %-11s %9s %7s %5s %9s\n", "#", "name", "kind", "bytes", "steps", "stack",
           "offset");
  for (size_t i = 0; i < p.buffers.size(); ++i) {
    const Buffer& b = p.buffers[i];
    const Placement pc = i < pl.place.size() ? pl.place[i] : Placement{};
    o += fmt("  %3zu  %-24s %-11s %9lld %7s %5s %9lld\n", i, b.name.c_str(), to_string(b.kind),
             (long long)b.size, fmt("%d-%d", b.first, b.last).c_str(),
             stacks ? std::to_string(pc.stack).c_str() : "-", (long long)pc.offset);
  }
  o += "\nsteps (occupancy in bytes; live buffers as #index):\n";
  if (stacks)
    o += fmt("  %4s  %-16s %9s %9s %9s  %s\n", "step", "node", "stack 0", "stack 1", "total",
             "live");
  else
    o += fmt("  %4s  %-16s %9s %9s  %s\n", "step", "node", "used", "live B", "live");
  const auto occ = occupancy(p);
  for (size_t s = 0; s < occ.size(); ++s) {
    std::string live;
    int64_t live_bytes = 0;
    for (size_t i = 0; i < p.buffers.size(); ++i)
      if (p.buffers[i].first <= int(s) && int(s) <= p.buffers[i].last) {
        live += (live.empty() ? "#" : " #") + std::to_string(i);
        live_bytes += p.buffers[i].size;
      }
    const int64_t total = occ[s][0] + (stacks ? occ[s][1] : 0);
    const bool at_peak = stacks ? (occ[s][0] == pl.stack_peak[0] && pl.stack_peak[0] > 0) ||
                                      (occ[s][1] == pl.stack_peak[1] && pl.stack_peak[1] > 0)
                                : total == pl.peak;
    if (stacks)
      o += fmt("  %4zu  %-16s %9lld %9lld %9lld  %s%s\n", s, node_at(g, p, int(s)).c_str(),
               (long long)occ[s][0], (long long)occ[s][1], (long long)total, live.c_str(),
               at_peak ? "  <- peak" : "");
    else
      o += fmt("  %4zu  %-16s %9lld %9lld  %s%s\n", s, node_at(g, p, int(s)).c_str(),
               (long long)total, (long long)live_bytes, live.c_str(), at_peak ? "  <- peak" : "");
  }
  bool any_stream = false;
  for (const WeightStream& ws : p.stream) any_stream |= !ws.reason.empty();
  if (any_stream) {
    o += "\nweight streaming:\n";
    for (size_t i = 0; i < p.stream.size() && i < g.nodes.size(); ++i)
      if (!p.stream[i].reason.empty())
        o += "  " + g.nodes[i].name + ": " + p.stream[i].reason + "\n";
  }
  o += fmt("\nL3 image: %lld B (input at %lld)\n", (long long)p.l3_size,
           (long long)p.l3_input_offset);
  for (size_t i = 0; i < p.l3.size() && i < g.nodes.size(); ++i) {
    const L3Params& l = p.l3[i];
    if (l.weights_offset < 0 && l.bias_offset < 0) continue;
    o += fmt("  %-16s weights %8lld B at %8lld, bias %6lld B at %8lld\n", g.nodes[i].name.c_str(),
             (long long)l.weights_bytes, (long long)l.weights_offset, (long long)l.bias_bytes,
             (long long)l.bias_offset);
  }
  return o;
}

std::string describe_json(const Graph& g, const MemoryPlan& p) {
  const Plan& pl = p.plan;
  std::string o = "{\n";
  o += "  \"planner\": " + json_str(pl.planner) + ",\n";
  o += fmt("  \"peak\": %lld,\n  \"stack_peak\": [%lld, %lld],\n  \"lower_bound\": %lld,\n",
           (long long)pl.peak, (long long)pl.stack_peak[0], (long long)pl.stack_peak[1],
           (long long)pl.lower_bound);
  o += fmt("  \"efficiency\": %.6f,\n  \"optimal\": %s,\n", pl.efficiency(),
           pl.optimal ? "true" : "false");
  o += "  \"note\": " + json_str(pl.note) + ",\n";
  o += "  \"order\": [";
  for (size_t s = 0; s < p.order.size(); ++s)
    o += (s ? ", " : "") + json_str(node_at(g, p, int(s)));
  o += "],\n  \"buffers\": [\n";
  for (size_t i = 0; i < p.buffers.size(); ++i) {
    const Buffer& b = p.buffers[i];
    const Placement pc = i < pl.place.size() ? pl.place[i] : Placement{};
    o += "    {\"name\": " + json_str(b.name) + ", \"kind\": " + json_str(to_string(b.kind)) +
         fmt(", \"size\": %lld, \"first\": %d, \"last\": %d, \"stack\": %d, \"offset\": %lld}",
             (long long)b.size, b.first, b.last, pc.stack, (long long)pc.offset) +
         (i + 1 < p.buffers.size() ? ",\n" : "\n");
  }
  o += "  ],\n  \"steps\": [\n";
  const auto occ = occupancy(p);
  for (size_t s = 0; s < occ.size(); ++s) {
    std::string live;
    for (size_t i = 0; i < p.buffers.size(); ++i)
      if (p.buffers[i].first <= int(s) && int(s) <= p.buffers[i].last)
        live += (live.empty() ? "" : ", ") + std::to_string(i);
    o += fmt("    {\"step\": %zu, \"node\": ", s) + json_str(node_at(g, p, int(s))) +
         fmt(", \"occupancy\": [%lld, %lld], \"live\": [", (long long)occ[s][0],
             (long long)occ[s][1]) +
         live + "]}" + (s + 1 < occ.size() ? ",\n" : "\n");
  }
  o += "  ],\n  \"stream\": [\n";
  for (size_t i = 0; i < p.stream.size() && i < g.nodes.size(); ++i) {
    const WeightStream& ws = p.stream[i];
    o += "    {\"node\": " + json_str(g.nodes[i].name) +
         fmt(", \"prefetched\": %s, \"chunks\": %d, \"out_channels_per_chunk\": %d, "
             "\"chunk_bytes\": %lld, \"reason\": ",
             ws.prefetched ? "true" : "false", ws.chunks, ws.out_channels_per_chunk,
             (long long)ws.chunk_bytes) +
         json_str(ws.reason) + "}" + (i + 1 < p.stream.size() ? ",\n" : "\n");
  }
  o += fmt("  ],\n  \"l3\": {\"size\": %lld, \"input_offset\": %lld, \"nodes\": [\n",
           (long long)p.l3_size, (long long)p.l3_input_offset);
  for (size_t i = 0; i < p.l3.size() && i < g.nodes.size(); ++i) {
    const L3Params& l = p.l3[i];
    o += "    {\"node\": " + json_str(g.nodes[i].name) +
         fmt(", \"weights_offset\": %lld, \"weights_bytes\": %lld, \"bias_offset\": %lld, "
             "\"bias_bytes\": %lld}",
             (long long)l.weights_offset, (long long)l.weights_bytes, (long long)l.bias_offset,
             (long long)l.bias_bytes) +
         (i + 1 < p.l3.size() ? ",\n" : "\n");
  }
  o += "  ]}\n}\n";
  return o;
}

}  // namespace at::mem
