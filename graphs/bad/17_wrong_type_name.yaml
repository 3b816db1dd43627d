# bad graph: wrong type name
name: [a, b]
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
