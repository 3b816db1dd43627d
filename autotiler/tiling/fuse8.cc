#include "tiling/fuse8.h"

#include <algorithm>

#include "ops/int8/fusion.h"

namespace at {

Graph fuse_int8_epilogues(const Graph& g, std::vector<int>* origin) {
  Graph r = g;
  origin->clear();
  for (size_t i = 0; i < g.nodes.size(); ++i) origin->push_back(int(i));
  for (const Tensor& t : g.tensors)
    if (!int8::is8(t)) return r;
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t ci = 0; ci < r.nodes.size() && !changed; ++ci) {
      const Node& c = r.nodes[ci];
      if (c.inputs.size() != 1) continue;
      const std::string t = c.inputs[0];
      const int pi = r.producer(t);
      if (pi < 0) continue;
      int readers = 0;
      for (const Node& n : r.nodes) readers += int(std::count(n.inputs.begin(), n.inputs.end(), t));
      if (readers != 1 || std::count(r.outputs.begin(), r.outputs.end(), t)) continue;
      Node& p = r.nodes[size_t(pi)];
      if (!int8::can_fuse(r, p, c)) continue;
      int8::fuse_into(&p, c);
      r.tensors.erase(std::find_if(r.tensors.begin(), r.tensors.end(),
                                   [&](const Tensor& x) { return x.name == t; }));
      r.nodes.erase(r.nodes.begin() + long(ci));
      origin->erase(origin->begin() + long(ci));
      changed = true;
    }
  }
  return r;
}

}  // namespace at
