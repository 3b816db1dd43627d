# bad graph: cyclic edge
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: a
    inputs: [b_out]
    output: a_out
    body: [relu]
  - name: b
    inputs: [a_out]
    output: b_out
    body: [relu]
