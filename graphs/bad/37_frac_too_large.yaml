# bad graph: frac too large
name: bad
input: {name: x, shape: [2, 8, 8], frac: 16}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
