#include "random_ir_graph.h"

#include <random>
#include <vector>

namespace at::test {
namespace {

struct T {
  std::string name;
  int c, h, w;
  int frac;
};

class Gen {
 public:
  Gen(uint32_t seed, bool fx, bool codegen8 = false) : rng_(seed), fx_(fx), cg8_(codegen8) {}

  int rnd(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin() { return rnd(0, 1) == 1; }

  // A name, sometimes one that YAML must quote.
  std::string name(const std::string& base) {
    static const char* odd[] = {"a b", "x:y", "1", "true", "q\"uote", "é", "-m", "[s]", "#h"};
    const std::string n = rnd(0, 5) == 0 ? std::string(odd[rnd(0, 8)]) + "_" + base : base;
    std::string q = "\"";
    for (char ch : n) {
      if (ch == '"' || ch == '\\') q += '\\';
      q += ch;
    }
    return q + "\"";
  }

  std::string pair(int h, int w) {
    if (h == w && coin()) return std::to_string(h);
    return "[" + std::to_string(h) + ", " + std::to_string(w) + "]";
  }
  std::string pads(int t, int l, int b, int r) {
    if (t == l && t == b && t == r && coin()) return std::to_string(t);
    if (t == b && l == r && coin()) return "[" + std::to_string(t) + ", " + std::to_string(l) + "]";
    return "[" + std::to_string(t) + ", " + std::to_string(l) + ", " + std::to_string(b) + ", " +
           std::to_string(r) + "]";
  }
  static int out_dim(int n, int k, int s, int p0, int p1, bool ceil) {
    const int span = n + p0 + p1 - k;
    if (span < 0) return 0;
    int o = ceil ? (span + s - 1) / s + 1 : span / s + 1;
    if (ceil && (o - 1) * s >= n + p0) --o;
    return o;
  }

  // A window over a (h, w) map: kernel, stride, pads (each < kernel), output >= 1.
  bool window(const T& in, bool ceil, std::string* attrs, int* oh, int* ow, bool pool) {
    for (int tries = 0; tries < 20; ++tries) {
      const int kh = rnd(1, std::min(5, in.h + 2)), kw = rnd(1, std::min(5, in.w + 2));
      const int sh = rnd(1, 3), sw = rnd(1, 3);
      const int pt = rnd(0, kh - 1), pb = rnd(0, kh - 1), pl = rnd(0, kw - 1), pr = rnd(0, kw - 1);
      *oh = out_dim(in.h, kh, sh, pt, pb, ceil);
      *ow = out_dim(in.w, kw, sw, pl, pr, ceil);
      if (*oh < 1 || *ow < 1) continue;
      *attrs = "k: " + pair(kh, kw);
      if (!(pool && sh == kh && sw == kw && coin())) *attrs += ", stride: " + pair(sh, sw);
      if (pt || pl || pb || pr || coin()) *attrs += ", pad: " + pads(pt, pl, pb, pr);
      return true;
    }
    return false;
  }

  std::string param(int seed, int lo, int hi) {
    std::string s = "{synthetic: {seed: " + std::to_string(seed) + ", range: [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]}";
    if (fx_) s += ", frac: 8";
    return s + "}";
  }

  std::string run(const std::string& dtype) {
    std::string y = "name: " + name("g") + "\n";
    if (!fx_) y += "dtype: " + dtype + "\n";
    if (fx_ && coin()) y += "mode: int32\n";
    T x{name("x"), rnd(1, 6), rnd(1, 12), rnd(1, 12), 8};
    y += "input:\n  name: " + x.name + "\n  shape: [" + std::to_string(x.c) + ", " +
         std::to_string(x.h) + ", " + std::to_string(x.w) + "]\n";
    if (fx_) y += "  frac: 8\n";
    y += "nodes:\n";
    std::vector<T> ts = {x};
    const int nodes = rnd(1, 10);
    for (int i = 0; i < nodes; ++i) {
      const T in = ts[size_t(rnd(std::max(0, int(ts.size()) - 3), int(ts.size()) - 1))];
      T out{name("t" + std::to_string(i)), in.c, in.h, in.w, in.frac};
      std::string body, extra, pro, epi;
      std::vector<std::string> inputs = {in.name};
      int kind = rnd(0, 15);
      // The ops the int8 code generator runs: dense and depthwise conv, plain max and
      // average pools, the activations, concat, add, slice, flatten, linear,
      // global_avg_pool, softmax.
      while (cg8_ && kind == 2) kind = rnd(0, 15);
      if (kind <= 2) {  // conv: dense, grouped or depthwise
        std::string attrs;
        int oh, ow;
        if (!window(in, false, &attrs, &oh, &ow, false)) continue;
        int group = 1;
        if (kind == 1) group = in.c;                   // depthwise
        if (kind == 2) group = in.c % 2 == 0 ? 2 : 1;  // grouped
        // int8 code generation: some dense convs grouped (neither 1 nor depthwise).
        if (cg8_ && kind == 0 && rnd(0, 3) == 0)
          for (int gr = std::min(8, in.c - 1); gr >= 2; --gr)
            if (in.c % gr == 0 && coin()) {
              group = gr;
              break;
            }
        const int cout = group * rnd(1, 3);
        attrs += ", out: " + std::to_string(cout);
        if (group != 1 || coin()) attrs += ", group: " + std::to_string(group);
        body = "conv: {" + attrs + "}";
        extra = "    weights: " + param(2 * i, -64, 64) + "\n";
        if (coin()) {
          pro = "[set_bias]";
          extra += "    bias: " + param(2 * i + 1, -256, 255) + "\n";
        }
        if (fx_ && coin()) epi = "[relu]";
        out.c = cout, out.h = oh, out.w = ow, out.frac = 8;
      } else if (kind <= 4) {  // pools
        const bool avg = kind == 4, ceil = coin();
        std::string attrs;
        int oh, ow;
        if (!window(in, ceil, &attrs, &oh, &ow, true)) continue;
        if (ceil) attrs += ", ceil_mode: true";
        if (avg && coin())
          attrs += ", count_include_pad: " + std::string(coin() ? "true" : "false");
        body = std::string(avg ? "avg_pool" : "max_pool") + ": {" + attrs + "}";
        out.h = oh, out.w = ow;
      } else if (kind == 5) {
        body = "relu";
      } else if (kind == 6) {
        body = "sigmoid";
        if (fx_) out.frac = rnd(8, 15);
      } else if (kind == 7) {
        body = coin() ? "leaky_relu"
                      : "leaky_relu: {alpha: " + std::to_string(rnd(1, 50) / 100.0) + "}";
      } else if (kind == 8) {
        const int lo = rnd(-3, 1), hi = lo + rnd(0, 6);
        body = coin() ? "clip: {min: 0, max: 6}"
                      : "clip: {min: " + std::to_string(lo) + ", max: " + std::to_string(hi) + "}";
      } else if (kind == 9) {
        body = "softmax";
        if (fx_) out.frac = rnd(8, 15);
      } else if (kind == 10) {  // concat with earlier tensors of the same map size
        for (const T& t : ts)
          if (t.h == in.h && t.w == in.w && t.frac == in.frac && inputs.size() < 4 && coin()) {
            inputs.push_back(t.name);
            out.c += t.c;
          }
        if (inputs.size() < 2) {
          inputs.push_back(in.name);
          out.c += in.c;
        }
        body = "concat";
      } else if (kind == 11) {
        const T* other = nullptr;
        for (const T& t : ts)
          if (t.c == in.c && t.h == in.h && t.w == in.w && t.frac == in.frac && coin()) other = &t;
        inputs.push_back(other ? other->name : in.name);
        body = "add";
      } else if (kind == 12) {
        const int b = rnd(0, in.c - 1), e = rnd(b + 1, in.c);
        body = "slice: {begin: " + std::to_string(b) + ", end: " + std::to_string(e) + "}";
        out.c = e - b;
      } else if (kind == 13) {
        body = "flatten";
        out.c = in.c * in.h * in.w, out.h = out.w = 1;
      } else if (kind == 14) {
        const int n = rnd(1, 6);
        body = "linear: {out: " + std::to_string(n) + "}";
        extra = "    weights: " + param(2 * i, -64, 64) + "\n";
        if (coin()) extra += "    bias: " + param(2 * i + 1, -256, 255) + "\n";
        out.c = n, out.h = out.w = 1, out.frac = 8;
      } else {
        body = "global_avg_pool";
        out.h = out.w = 1;
      }
      y += "  - name: " + name("n" + std::to_string(i)) + "\n    inputs: [";
      for (size_t k = 0; k < inputs.size(); ++k) y += (k ? ", " : "") + inputs[k];
      y += "]\n";
      if (fx_)
        y += "    output: {name: " + out.name + ", frac: " + std::to_string(out.frac) + "}\n";
      else
        y += "    output: " + out.name + "\n";
      if (!pro.empty()) y += "    prologue: " + pro + "\n";
      y += "    body: [" + body + "]\n";
      if (!epi.empty()) y += "    epilogue: " + epi + "\n";
      y += extra;
      ts.push_back(out);
    }
    if (ts.size() == 1) {  // every node was skipped: one relu
      y += "  - name: r\n    inputs: [" + x.name +
           "]\n    output: " + (fx_ ? "{name: r, frac: 8}" : std::string("r")) +
           "\n    body: [relu]\n";
    }
    return y;
  }

 private:
  std::mt19937 rng_;
  bool fx_;
  bool cg8_;
};

}  // namespace

std::string random_ir_graph(uint32_t seed, const std::string& dtype) {
  return Gen(seed, dtype == "fixed16").run(dtype);
}

std::string random_int8_codegen_graph(uint32_t seed) {
  return Gen(seed, false, true).run("float32");
}

}  // namespace at::test
