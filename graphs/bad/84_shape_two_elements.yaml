# A shape of two elements says how many it has.
name: x
input: {name: x, shape: [4, 4], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
outputs: [y]
