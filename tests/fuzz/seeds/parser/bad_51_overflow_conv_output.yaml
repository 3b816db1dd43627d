# bad graph: overflow conv output
name: bad
input: {name: x, shape: [1, 64, 64], frac: 8}
nodes:
  - name: c1
    inputs: [x]
    output: {name: y, frac: 8}
    prologue: [set_bias]
    body: [conv: {k: 1, out: 2000000000}]
    weights: {synthetic: {seed: 1}, frac: 8}
    bias: {synthetic: {seed: 2}, frac: 8}
