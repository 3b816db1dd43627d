# bad graph: a global_avg_pool over more values than its int32 sum holds exactly
name: bad
input: {name: x, shape: [2, 300, 300], frac: 8}
nodes:
  - name: g
    inputs: [x]
    output: y
    body: [global_avg_pool]
