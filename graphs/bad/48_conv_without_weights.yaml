# bad graph: conv without weights
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: c1
    inputs: [x]
    output: {name: y, frac: 8}
    body: [conv: {k: 3, stride: 1, pad: 1, out: 4}]
    epilogue: [relu]
