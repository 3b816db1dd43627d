# A classifier head on a global average pool, with synthetic parameters: conv + relu, a
# pool, global_avg_pool (C x H x W -> C x 1 x 1, the rounded mean of each channel) and a
# linear layer.
name: gap_head
input: {name: x, shape: [3, 24, 24], frac: 10}
nodes:
  - name: conv
    inputs: [x]
    output: {name: c, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 24}]
    epilogue: [relu]
    weights: {synthetic: {seed: 21}, frac: 12}
    bias: {synthetic: {seed: 22}, frac: 10}
  - name: pool
    inputs: [c]
    output: p
    body: [max_pool: {k: 2}]
  - name: gap
    inputs: [p]
    output: g
    body: [global_avg_pool]
  - name: fc
    inputs: [g]
    output: {name: logits, frac: 8}
    body: [linear: {out: 5}]
    weights: {synthetic: {seed: 23, range: [-64, 63]}, frac: 10}
    bias: {synthetic: {seed: 24}, frac: 8}
