// Names and paths through `generate` into a compiler run: the fuzz input gives a node name, a
// tensor name and the banner's source name (split at the first two 0xff bytes; any other
// byte is kept). The graph either is rejected with a located error (names.yaml:LINE:COL:
// error: ...) or its emitted C compiles with -Werror against the host runtime and kernels
// and the program it links runs, printing every layer (flow/toolchain.h, flow/run.h).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "flow/compile.h"
#include "flow/run.h"
#include "front/parse.h"

namespace {

// A YAML double-quoted scalar holding exactly these bytes' code points.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (unsigned char c : s) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", c);
    q += buf;
  }
  return q + "\"";
}

[[noreturn]] void fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_names: %s\n%s\n", what.c_str(), detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256) return 0;
  std::string parts[3];
  int k = 0;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0xff && k < 2)
      ++k;
    else
      parts[k] += char(data[i]);
  }
  const std::string node = parts[0], tensor = parts[1];
  const std::string text =
      "name: fuzz\ninput: {name: x, shape: [2, 4, 4], frac: 8}\nnodes:\n"
      "  - name: " +
      quoted(node) +
      "\n    inputs: [x]\n"
      "    output: {name: " +
      quoted(tensor) +
      ", frac: 8}\n"
      "    body: [conv: {k: 3, pad: 1, out: 2}]\n"
      "    weights: {synthetic: {seed: 1}, frac: 8}\n"
      "outputs: [" +
      quoted(tensor) + "]\n";
  at::Graph g;
  std::string err;
  if (!at::parse_graph_text(text, "names.yaml", &g, &err)) {
    if (err.rfind("names.yaml:", 0) != 0 || err.find(": error: ") == std::string::npos)
      fail("a rejected graph without a located error", err + "\n" + text);
    return 0;
  }
  at::RunOptions o;
  o.target = at::Target::kHost;
  o.compile.source_name = parts[2];
  at::RunResult r;
  if (!at::run_graph(g, o, &r, &err)) fail("an accepted graph whose C does not build or run", err);
  if (!r.bit_exact || r.layers.size() != 1 || r.layers[0].name != g.nodes[0].name)
    fail("the program's output does not read back", r.console);
  return 0;
}
