# bad graph: duplicate tensor name
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: r1
    inputs: [x]
    output: y
    body: [relu]
  - name: r2
    inputs: [x]
    output: y
    body: [relu]
