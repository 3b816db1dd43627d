// libFuzzer target: the graph parser and verifier on arbitrary text. It must never crash,
// leak, hang or let an exception out; on success the graph must be self-consistent enough
// for the statistics pass, and the graph writer's text must parse again to the same text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "front/parse.h"
#include "front/stats.h"
#include "front/write_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  at::Graph g;
  std::string err;
  if (at::parse_graph_text(text, "fuzz.yaml", &g, &err)) {
    const at::GraphStats s = at::graph_stats(g);
    if (s.params < 0 || s.macs < 0 || g.tensors.size() != g.nodes.size() + 1) __builtin_trap();
    for (const at::Node& n : g.nodes) (void)at::describe(n);
    const std::string written = at::write_graph(g);
    at::Graph h;
    if (!at::parse_graph_text(written, "fuzz.yaml", &h, &err) || at::write_graph(h) != written)
      __builtin_trap();
  } else if (err.empty()) {
    __builtin_trap();  // a failure always says why
  }
  return 0;
}
