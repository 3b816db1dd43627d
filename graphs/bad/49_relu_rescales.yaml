# bad graph: relu rescales
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: {name: y, frac: 9}
    body: [relu]
