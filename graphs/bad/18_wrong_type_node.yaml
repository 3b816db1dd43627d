# bad graph: wrong type node
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - relu
