# bad graph: global_avg_pool takes no parameters
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: g
    inputs: [x]
    output: y
    body: [global_avg_pool: {k: 8}]
