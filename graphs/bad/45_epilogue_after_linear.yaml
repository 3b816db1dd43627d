# bad graph: epilogue after linear
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: fc
    inputs: [x]
    output: {name: y, frac: 8}
    body: [linear: {out: 3}]
    epilogue: [relu]
    weights: {synthetic: {seed: 1}, frac: 8}
