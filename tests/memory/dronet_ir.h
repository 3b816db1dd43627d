// DroNet (PULP variant, DRONET.md's table) as a Graph built by hand, for the memory tests
// and the benchmark. Names follow the release: conv1..conv10, dense1, dense2; the adds of
// the three residual blocks have their own output tensors (not in place).
#pragma once

#include <string>
#include <vector>

#include "ir/graph.h"

namespace at::mem::testing {

inline Graph dronet_graph() {
  Graph g;
  g.name = "dronet";
  g.input.tensor = "input";
  g.input.frame_w = 324;
  g.input.frame_h = 244;
  g.input.crop_x = 62;
  g.input.crop_y = 44;
  auto tensor = [&](const std::string& n, int c, int h, int w) {
    Tensor t;
    t.name = n;
    t.shape = Shape{c, h, w};
    t.frac = 11;
    g.tensors.push_back(t);
  };
  tensor("input", 1, 200, 200);
  g.tensors.back().frac = 8;
  auto param = [](int64_t count, int frac) {
    Param p;
    p.count = count;
    p.frac = frac;
    return p;
  };
  auto op = [](OpKind k, Stage s, int ks = 1, int st = 1, int pad = 0) {
    Op o;
    o.kind = k;
    o.stage = s;
    o.kh = o.kw = ks;
    o.sh = o.sw = st;
    o.pad_top = o.pad_left = o.pad_bottom = o.pad_right = pad;
    return o;
  };
  auto conv = [&](const std::string& name, const std::string& in, const std::string& out, int cin,
                  int cout, int k, int s, int oh, bool relu, bool pool = false) {
    Node n;
    n.name = name;
    n.inputs = {in};
    n.output = out;
    n.ops.push_back(op(OpKind::kSetBias, Stage::kPrologue));
    n.ops.push_back(op(OpKind::kConv, Stage::kBody, k, s, (k - 1) / 2));
    if (pool) n.ops.push_back(op(OpKind::kMaxPool, Stage::kEpilogue, 2, 2));
    if (relu) n.ops.push_back(op(OpKind::kRelu, Stage::kEpilogue));
    n.weights = param(int64_t(cout) * cin * k * k, 14);
    n.bias = param(cout, 11);
    g.nodes.push_back(n);
    tensor(out, cout, oh, oh);
  };
  auto eltwise = [&](const std::string& name, std::vector<std::string> in, const std::string& out,
                     bool add, bool relu) {
    Node n;
    n.name = name;
    n.inputs = std::move(in);
    n.output = out;
    if (add) n.ops.push_back(op(OpKind::kAdd, Stage::kBody));
    if (relu) n.ops.push_back(op(OpKind::kRelu, add ? Stage::kEpilogue : Stage::kBody));
    const Tensor* t = g.tensor(n.inputs[0]);
    const Shape sh = t->shape;
    g.nodes.push_back(n);
    tensor(out, sh.c, sh.h, sh.w);
  };
  auto dense = [&](const std::string& name, const std::string& in, const std::string& out) {
    Node n;
    n.name = name;
    n.inputs = {in};
    n.output = out;
    n.ops.push_back(op(OpKind::kLinear, Stage::kBody));
    n.weights = param(6272, 11);
    n.bias = param(1, 11);
    g.nodes.push_back(n);
    tensor(out, 1, 1, 1);
  };
  conv("conv1", "input", "conv1_out", 1, 32, 5, 2, 50, false, true);     // 0
  eltwise("relu1", {"conv1_out"}, "relu1_out", false, true);             // 1
  conv("conv2", "relu1_out", "conv2_out", 32, 32, 3, 2, 25, true);       // 2
  conv("conv3", "conv2_out", "conv3_out", 32, 32, 3, 1, 25, false);      // 3
  conv("conv4", "conv1_out", "conv4_out", 32, 32, 1, 2, 25, false);      // 4
  eltwise("add1", {"conv3_out", "conv4_out"}, "add1_out", true, false);  // 5
  eltwise("relu2", {"add1_out"}, "relu2_out", false, true);              // 6
  conv("conv5", "relu2_out", "conv5_out", 32, 64, 3, 2, 13, true);       // 7
  conv("conv6", "conv5_out", "conv6_out", 64, 64, 3, 1, 13, false);      // 8
  conv("conv7", "add1_out", "conv7_out", 32, 64, 1, 2, 13, false);       // 9
  eltwise("add2", {"conv6_out", "conv7_out"}, "add2_out", true, false);  // 10
  eltwise("relu3", {"add2_out"}, "relu3_out", false, true);              // 11
  conv("conv8", "relu3_out", "conv8_out", 64, 128, 3, 2, 7, true);       // 12
  conv("conv9", "conv8_out", "conv9_out", 128, 128, 3, 1, 7, false);     // 13
  conv("conv10", "add2_out", "conv10_out", 64, 128, 1, 2, 7, false);     // 14
  eltwise("add3", {"conv9_out", "conv10_out"}, "add3_out", true, true);  // 15
  dense("dense1", "add3_out", "steering");                               // 16
  dense("dense2", "add3_out", "collision");                              // 17
  g.outputs = {"steering", "collision"};
  return g;
}

}  // namespace at::mem::testing
