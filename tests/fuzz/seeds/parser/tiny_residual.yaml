# A tiny residual block with synthetic parameters: conv+relu, conv, a 1x1 shortcut, a
# saturating add with ReLU, a pool and a classifier. Small enough to check by hand and to
# tile in tests; every kind of node kernel appears once.
name: tiny_residual
input: {name: x, shape: [4, 16, 16], frac: 10}
nodes:
  - name: conv_a
    inputs: [x]
    output: {name: a, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 8}]
    epilogue: [relu]
    weights: {synthetic: {seed: 11}, frac: 12}
    bias: {synthetic: {seed: 12}, frac: 10}
  - name: conv_b
    inputs: [a]
    output: {name: b, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 8}]
    weights: {synthetic: {seed: 13}, frac: 12}
    bias: {synthetic: {seed: 14}, frac: 10}
  - name: shortcut
    inputs: [x]
    output: {name: s, frac: 10}
    body: [conv: {k: 1, stride: 2, out: 8}]
    weights: {synthetic: {seed: 15}, frac: 10}
    mode: int32
  - name: sum
    inputs: [b, s]
    output: sum
    body: [add]
    epilogue: [relu]
  - name: pool
    inputs: [sum]
    output: p
    body: [max_pool: {k: 2}]
  - name: fc
    inputs: [p]
    output: {name: logits, frac: 8}
    body: [linear: {out: 10}]
    weights: {synthetic: {seed: 16, range: [-64, 63]}, frac: 10}
    bias: {synthetic: {seed: 17}, frac: 8}
