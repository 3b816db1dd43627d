# bad graph: self loop
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: a
    inputs: [a_out]
    output: a_out
    body: [relu]
