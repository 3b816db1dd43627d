# bad graph: dangling edge
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
  - name: s
    inputs: [yy]
    output: z
    body: [relu]
