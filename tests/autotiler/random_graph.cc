#include "random_graph.h"

#include <algorithm>
#include <random>
#include <vector>

#include "rt/rt.h"

namespace at::test {
namespace {

struct T {
  std::string name;
  int c, h, w, frac;
};

class Gen {
 public:
  explicit Gen(uint32_t seed) : rng_(seed) {}
  int in(int lo, int hi) { return lo + int(rng_() % uint32_t(hi - lo + 1)); }
  bool chance(int percent) { return in(1, 100) <= percent; }

 private:
  std::mt19937 rng_;  // fully specified by the standard: same sequence everywhere
};

std::string shape(const T& t) {
  return "[" + std::to_string(t.c) + ", " + std::to_string(t.h) + ", " + std::to_string(t.w) + "]";
}

}  // namespace

RandomCase random_case(uint32_t seed) {
  Gen r(seed * 2654435761u + 7);
  RandomCase rc;
  rc.seed = seed;
  rc.l1_budget = std::min<int64_t>(int64_t(r.in(8, 64)) * 1024, RT_L1_HEAP_SIZE);
  rc.cores = r.in(1, 8);
  const bool int32 = r.chance(50);
  const int lo = r.chance(30) ? -4096 : -256, hi = -lo - 1;
  std::vector<T> ts;
  T x{"x", r.in(1, 8), r.in(4, 28), r.in(4, 28), r.in(6, 10)};
  ts.push_back(x);
  std::string y;
  y += "name: random_" + std::to_string(seed) + "\n";
  y += std::string("mode: ") + (int32 ? "int32" : "per_input_channel") + "\n";
  y += "input: {name: x, shape: " + shape(x) + ", frac: " + std::to_string(x.frac) + "}\n";
  y += "nodes:\n";
  const int nodes = r.in(1, 6);
  uint32_t pseed = seed * 100;
  auto param = [&](const char* key, int frac) {
    return std::string("    ") + key + ": {synthetic: {seed: " + std::to_string(++pseed) +
           ", range: [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "]}, frac: " + std::to_string(frac) + "}\n";
  };
  // Concats draw from a generator of their own: a graph that gets none is the one the seed
  // gave before concat was drawn.
  Gen cr(seed * 40503u + 11);
  auto concat = [&](int i) {
    const T anchor = ts.back();
    std::vector<T> same;  // tensors a concat with the anchor can take: one H x W, one frac
    for (const T& t : ts)
      if (t.h == anchor.h && t.w == anchor.w && t.frac == anchor.frac) same.push_back(t);
    const int k = cr.in(2, 4);
    std::vector<T> ins = {anchor};
    for (int j = 1; j < k; ++j) {
      if (same.size() > 1 && cr.chance(60)) {  // an earlier tensor, maybe an input already
        ins.push_back(same[size_t(cr.in(0, int(same.size()) - 1))]);
        continue;
      }
      // A new branch from the anchor: a ReLU, or a shape-keeping conv at the anchor's frac.
      T b{"b" + std::to_string(i) + "_" + std::to_string(j), anchor.c, anchor.h, anchor.w,
          anchor.frac};
      y += "  - name: nb" + std::to_string(i) + "_" + std::to_string(j) + "\n";
      y += "    inputs: [" + anchor.name + "]\n";
      if (cr.chance(50)) {
        y += "    output: " + b.name + "\n    body: [relu]\n";
      } else {
        const int kk = std::min(anchor.h, anchor.w) >= 3 && cr.chance(50) ? 3 : 1;
        b.c = cr.in(1, 8);
        y += "    output: {name: " + b.name + ", frac: " + std::to_string(b.frac) + "}\n";
        y += "    body: [conv: {k: " + std::to_string(kk) +
             ", stride: 1, pad: " + std::to_string(kk / 2) + ", out: " + std::to_string(b.c) +
             "}]\n";
        y += param("weights", std::clamp(cr.in(0, 14), 0, 15));
      }
      ts.push_back(b);
      same.push_back(b);
      ins.push_back(b);
    }
    T out{"u" + std::to_string(i), 0, anchor.h, anchor.w, anchor.frac};
    y += "  - name: nc" + std::to_string(i) + "\n    inputs: [";
    for (size_t j = 0; j < ins.size(); ++j) {
      y += (j ? ", " : "") + ins[j].name;
      out.c += ins[j].c;
    }
    y += "]\n    output: " + out.name + "\n    body: [concat]\n";
    ts.push_back(out);
  };
  for (int i = 0; i < nodes; ++i) {
    if (cr.chance(25) && ts.back().c <= 32) concat(i);
    const T& last = ts.back();
    const T& src = r.chance(70) ? last : ts[size_t(r.in(0, int(ts.size()) - 1))];
    const std::string name = "n" + std::to_string(i);
    // Pairs of tensors an add can take: same shape and same fractional bits (the verifier
    // rejects an add that would need a rescale).
    std::vector<std::pair<int, int>> pairs;
    for (size_t a = 0; a < ts.size(); ++a)
      for (size_t b = a + 1; b < ts.size(); ++b)
        if (ts[a].c == ts[b].c && ts[a].h == ts[b].h && ts[a].w == ts[b].w &&
            ts[a].frac == ts[b].frac)
          pairs.push_back({int(a), int(b)});
    const int pick = r.in(1, 100);
    T out{"t" + std::to_string(i), src.c, src.h, src.w, src.frac};
    y += "  - name: " + name + "\n";
    if (i == nodes - 1 && pick <= 15 && src.c * src.h * src.w <= 4096) {
      out.c = r.in(1, 8);
      out.h = out.w = 1;
      out.frac = r.in(8, 12);
      const int wf = std::clamp(out.frac - src.frac + r.in(0, 10), 0, 15);
      y += "    inputs: [" + src.name + "]\n";
      y += "    output: {name: " + out.name + ", frac: " + std::to_string(out.frac) + "}\n";
      y += "    body: [linear: {out: " + std::to_string(out.c) + "}]\n";
      y += param("weights", wf) + param("bias", out.frac);
    } else if (pick <= 30 && !pairs.empty()) {
      const auto& p = pairs[size_t(r.in(0, int(pairs.size()) - 1))];
      out = ts[size_t(p.first)];
      out.name = "t" + std::to_string(i);
      y += "    inputs: [" + ts[size_t(p.first)].name + ", " + ts[size_t(p.second)].name + "]\n";
      y += "    output: " + out.name + "\n";
      y += "    body: [add]\n";
      if (r.chance(40)) y += "    epilogue: [relu]\n";
    } else if (pick <= 40) {
      y += "    inputs: [" + src.name + "]\n";
      y += "    output: " + out.name + "\n";
      y += "    body: [relu]\n";
    } else if (pick <= 50 && src.h >= 3 && src.w >= 3) {
      const int k = r.in(2, 3), s = r.in(1, 2);
      out.h = (src.h - k) / s + 1;
      out.w = (src.w - k) / s + 1;
      y += "    inputs: [" + src.name + "]\n";
      y += "    output: " + out.name + "\n";
      y += "    body: [max_pool: {k: " + std::to_string(k) + ", stride: " + std::to_string(s) +
           "}]\n";
      if (r.chance(30)) y += "    epilogue: [relu]\n";
    } else {
      // conv; half of them keep the shape so that adds find partners.
      const bool same = r.chance(50);
      int k = same ? 2 * r.in(0, 2) + 1 : 2 * r.in(0, 2) + 1;
      while (k > std::min(src.h, src.w)) k -= 2;
      const int s = same ? 1 : r.in(1, 2);
      const int pad = same ? (k - 1) / 2 : r.in(0, (k - 1) / 2);
      out.c = same ? src.c : r.in(1, 16);
      out.h = (src.h + 2 * pad - k) / s + 1;
      out.w = (src.w + 2 * pad - k) / s + 1;
      // Shape-keeping convs often keep the Q format too, so that adds find partners.
      out.frac = same && r.chance(50) ? src.frac : r.in(8, 12);
      const int wf = std::clamp(out.frac - src.frac + r.in(0, 14), 0, 15);
      std::string epi;
      if (r.chance(40)) epi += "relu";
      if (!same && out.h >= 2 && out.w >= 2 && r.chance(30)) {
        epi += std::string(epi.empty() ? "" : ", ") + "max_pool: {k: 2, stride: 2}";
        out.h = (out.h - 2) / 2 + 1;
        out.w = (out.w - 2) / 2 + 1;
      }
      y += "    inputs: [" + src.name + "]\n";
      y += "    output: {name: " + out.name + ", frac: " + std::to_string(out.frac) + "}\n";
      const bool bias = r.chance(85);
      if (bias) y += "    prologue: [set_bias]\n";
      y += "    body: [conv: {k: " + std::to_string(k) + ", stride: " + std::to_string(s) +
           ", pad: " + std::to_string(pad) + ", out: " + std::to_string(out.c) + "}]\n";
      if (!epi.empty()) y += "    epilogue: [" + epi + "]\n";
      y += param("weights", wf);
      if (bias) y += param("bias", out.frac);
    }
    ts.push_back(out);
  }
  rc.yaml = y;
  return rc;
}

}  // namespace at::test
