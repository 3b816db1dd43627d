# bad graph: forward edge
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: a
    inputs: [b_out]
    output: a_out
    body: [relu]
  - name: b
    inputs: [x]
    output: b_out
    body: [relu]
