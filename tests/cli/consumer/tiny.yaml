# The consumer project's network: one conv with a ReLU and a linear head (synthetic weights).
name: tiny
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: conv
    inputs: [x]
    output: {name: c, frac: 8}
    body: [conv: {k: 3, pad: 1, out: 4}]
    epilogue: [relu]
    weights: {synthetic: {seed: 1, range: [-64, 63]}, frac: 8}
  - name: head
    inputs: [c]
    output: {name: y, frac: 8}
    body: [linear: {out: 2}]
    weights: {synthetic: {seed: 2, range: [-64, 63]}, frac: 8}
outputs: [y]
