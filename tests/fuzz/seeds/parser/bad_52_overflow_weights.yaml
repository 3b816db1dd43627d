# bad graph: overflow weights
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: fc
    inputs: [x]
    output: {name: y, frac: 8}
    body: [linear: {out: 100000000}]
    weights: {synthetic: {seed: 1}, frac: 8}
