# bad graph: wrong type shape
name: bad
input: {name: x, shape: 2x8x8, frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
