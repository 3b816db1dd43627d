# bad graph: global_avg_pool is a body op only
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: g
    inputs: [x]
    output: y
    body: [relu]
    epilogue: [global_avg_pool]
