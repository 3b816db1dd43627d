# bad graph: relu two inputs
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r
    inputs: [x, x]
    output: s
    body: [relu]
