# bad graph: pool stride negative
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: p
    inputs: [x]
    output: y
    body: [max_pool: {k: 2, stride: -1}]
