# bad graph: add one input
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes:
  - name: sum
    inputs: [x]
    output: s
    body: [add]
