// describe() and describe_json(): the plan as a per-step table and as JSON.
#include <cstdarg>
#include <cstdio>

#include "json/json.h"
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

int tensor_at(const Graph& g, const std::string& name) {
  for (size_t i = 0; i < g.tensors.size(); ++i)
    if (g.tensors[i].name == name) return int(i);
  return -1;
}

bool any_placement(const MemoryPlan& p) {
  for (const std::vector<InputPlacement>& v : p.placement)
    if (!v.empty()) return true;
  return false;
}

// Per concat: where its output sits and, per input, its slice and how it gets there.
std::string describe_placement(const Graph& g, const MemoryPlan& p) {
  if (!any_placement(p)) return "";
  std::string o = "\nconcat by placement (inputs written into their slices, or copied):\n";
  for (size_t i = 0; i < p.placement.size() && i < g.nodes.size(); ++i) {
    if (p.placement[i].empty()) continue;
    const Node& nd = g.nodes[i];
    const int t = tensor_at(g, nd.output);
    if (t < 0 || size_t(t) >= p.tensor_buffer.size()) continue;
    o += fmt("  %s: output %s in buffer #%d at +%lld%s\n", nd.name.c_str(), nd.output.c_str(),
             p.tensor_buffer[size_t(t)], (long long)p.tensor_offset[size_t(t)],
             placed_entirely(p, int(i)) ? ", no kernel" : "");
    for (size_t k = 0; k < p.placement[i].size() && k < nd.inputs.size(); ++k) {
      const InputPlacement& ip = p.placement[i][k];
      o += fmt("    %-20s %-18s %s\n", nd.inputs[k].c_str(),
               fmt("[%lld, %lld)", (long long)ip.offset, (long long)(ip.offset + ip.bytes)).c_str(),
               ip.placed ? "placed (its producer writes the slice)"
                         : ("copied (" + ip.why + ")").c_str());
    }
  }
  return o;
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
  // int8 graphs: a column with each buffer's data type.
  bool q8 = !g.tensors.empty();
  for (const Tensor& t : g.tensors)
    q8 = q8 && (t.dtype == DType::kInt8 || t.dtype == DType::kUint8);
  auto dtype = [&](const Buffer& b) -> std::string {
    if (b.kind == BufferKind::kWeights) return "int8 weights, int32 bias";
    const Tensor* t = g.tensor(b.name.substr(0, b.name.find('+')));
    return t ? to_string(t->dtype) : "";
  };
  o += fmt("  %3s  %-24s %-11s %9s %7s %5s %9s%s\n", "#", "name", "kind", "bytes", "steps", "stack",
           "offset", q8 ? "  dtype" : "");
  for (size_t i = 0; i < p.buffers.size(); ++i) {
    const Buffer& b = p.buffers[i];
    const Placement pc = i < pl.place.size() ? pl.place[i] : Placement{};
    o += fmt("  %3zu  %-24s %-11s %9lld %7s %5s %9lld%s\n", i, b.name.c_str(), to_string(b.kind),
             (long long)b.size, fmt("%d-%d", b.first, b.last).c_str(),
             stacks ? std::to_string(pc.stack).c_str() : "-", (long long)pc.offset,
             q8 ? ("  " + dtype(b)).c_str() : "");
  }
  o += describe_placement(g, p);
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
  json::Value j;
  j["planner"] = pl.planner;
  j["peak"] = pl.peak;
  j["stack_peak"] = {pl.stack_peak[0], pl.stack_peak[1]};
  j["lower_bound"] = pl.lower_bound;
  j["efficiency"] = pl.efficiency();
  j["optimal"] = pl.optimal;
  j["note"] = pl.note;
  json::Value& order = j["order"] = json::Value::array();
  for (size_t s = 0; s < p.order.size(); ++s) order.push_back(node_at(g, p, int(s)));
  json::Value& buffers = j["buffers"] = json::Value::array();
  for (size_t i = 0; i < p.buffers.size(); ++i) {
    const Buffer& b = p.buffers[i];
    const Placement pc = i < pl.place.size() ? pl.place[i] : Placement{};
    buffers.push_back({{"name", b.name},
                       {"kind", to_string(b.kind)},
                       {"size", b.size},
                       {"first", b.first},
                       {"last", b.last},
                       {"stack", pc.stack},
                       {"offset", pc.offset}});
  }
  json::Value& steps = j["steps"] = json::Value::array();
  const auto occ = occupancy(p);
  for (size_t s = 0; s < occ.size(); ++s) {
    json::Value live = json::Value::array();
    for (size_t i = 0; i < p.buffers.size(); ++i)
      if (p.buffers[i].first <= int(s) && int(s) <= p.buffers[i].last) live.push_back(i);
    steps.push_back({{"step", s},
                     {"node", node_at(g, p, int(s))},
                     {"occupancy", {occ[s][0], occ[s][1]}},
                     {"live", live}});
  }
  json::Value& stream = j["stream"] = json::Value::array();
  for (size_t i = 0; i < p.stream.size() && i < g.nodes.size(); ++i) {
    const WeightStream& ws = p.stream[i];
    stream.push_back({{"node", g.nodes[i].name},
                      {"prefetched", ws.prefetched},
                      {"chunks", ws.chunks},
                      {"out_channels_per_chunk", ws.out_channels_per_chunk},
                      {"chunk_bytes", ws.chunk_bytes},
                      {"reason", ws.reason}});
  }
  if (any_placement(p)) {
    json::Value& pl_j = j["placement"] = json::Value::array();
    for (size_t i = 0; i < p.placement.size() && i < g.nodes.size(); ++i) {
      if (p.placement[i].empty()) continue;
      const Node& nd = g.nodes[i];
      const int t = tensor_at(g, nd.output);
      json::Value ins = json::Value::array();
      for (size_t k = 0; k < p.placement[i].size() && k < nd.inputs.size(); ++k) {
        const InputPlacement& ip = p.placement[i][k];
        ins.push_back({{"tensor", nd.inputs[k]},
                       {"offset", ip.offset},
                       {"bytes", ip.bytes},
                       {"placed", ip.placed},
                       {"why", ip.why}});
      }
      pl_j.push_back({{"node", nd.name},
                      {"output", nd.output},
                      {"buffer", t >= 0 ? p.tensor_buffer[size_t(t)] : -1},
                      {"offset", t >= 0 ? p.tensor_offset[size_t(t)] : 0},
                      {"inputs", ins}});
    }
  }
  json::Value& l3 = j["l3"];
  l3["size"] = p.l3_size;
  l3["input_offset"] = p.l3_input_offset;
  json::Value& nodes = l3["nodes"] = json::Value::array();
  for (size_t i = 0; i < p.l3.size() && i < g.nodes.size(); ++i) {
    const L3Params& l = p.l3[i];
    nodes.push_back({{"node", g.nodes[i].name},
                     {"weights_offset", l.weights_offset},
                     {"weights_bytes", l.weights_bytes},
                     {"bias_offset", l.bias_offset},
                     {"bias_bytes", l.bias_bytes}});
  }
  // Six significant digits: the efficiency is a ratio of byte counts, and the table shows it
  // with one decimal of a percentage.
  return json::dump(j, 6);
}

}  // namespace at::mem
