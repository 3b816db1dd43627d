# bad graph: add frac mismatch
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: c1
    inputs: [x]
    output: {name: y, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 2}]
    epilogue: [relu]
    weights: {synthetic: {seed: 1}, frac: 8}
    bias: {synthetic: {seed: 2}, frac: 10}
  - name: sum
    inputs: [x, y]
    output: s
    body: [add]
