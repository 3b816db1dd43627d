# bad graph: duplicate key
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
    name: s
