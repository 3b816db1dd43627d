# bad graph: set_bias goes with conv only
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: p1
    inputs: [x]
    output: y
    prologue: [set_bias]
    body: [max_pool: {k: 2}]
    bias: {synthetic: {seed: 2}, frac: 8}
