# bad graph: weights on relu
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
    weights: {synthetic: {seed: 1}, frac: 8}
