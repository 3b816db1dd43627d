# bad graph: overflow input
name: bad
input: {name: x, shape: [2, 65536, 65536], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
