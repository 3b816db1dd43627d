#include "ops/placement.h"

#include <cstdio>
#include <map>

#include "ops/op.h"

namespace at {

bool places_inputs(const Node& n) {
  const OpDef* d = body_def(n);
  return d && d->places_inputs;
}

bool all_placed(const std::vector<InputPlacement>& inputs) {
  for (const InputPlacement& p : inputs)
    if (!p.placed) return false;
  return !inputs.empty();
}

namespace {

std::string scale_text(const Tensor& t) {
  if (t.dtype == DType::kFixed16) return "frac " + std::to_string(t.frac);
  char b[64];
  std::snprintf(b, sizeof b, "%s scale %.9g", to_string(t.dtype), double(t.scale));
  return b;
}

}  // namespace

std::vector<std::vector<InputPlacement>> place_inputs(const Graph& g) {
  std::vector<std::vector<InputPlacement>> out(g.nodes.size());
  // The placing node whose output already holds a tensor as a slice.
  std::map<std::string, std::string> slice_of;
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& nd = g.nodes[i];
    if (!places_inputs(nd)) continue;
    const Tensor* o = g.tensor(nd.output);
    if (!o) continue;
    int64_t at = 0;
    for (size_t k = 0; k < nd.inputs.size(); ++k) {
      const std::string& name = nd.inputs[k];
      const Tensor* t = g.tensor(name);
      InputPlacement p;
      p.offset = at;
      p.bytes = t ? t->bytes() : 0;
      at += p.bytes;
      size_t first = 0;
      while (nd.inputs[first] != name) ++first;
      if (!t) {
        p.why = "unknown tensor";
      } else if (g.producer(name) < 0) {
        p.why = "the network input";
      } else if (first != k) {
        p.why = "the same tensor as input " + std::to_string(first);
      } else if (slice_of.count(name)) {
        p.why = "already a slice of '" + slice_of[name] + "'";
      } else if (t->dtype != o->dtype || (t->dtype != DType::kFixed16 && t->scale != o->scale) ||
                 (t->dtype == DType::kFixed16 && t->frac != o->frac)) {
        p.why = scale_text(*t) + ", the output " + scale_text(*o);
      } else {
        p.placed = true;
        slice_of[name] = nd.output;
      }
      out[i].push_back(p);
    }
  }
  return out;
}

}  // namespace at
