# An empty 'outputs' is reported at its own value, not at 'nodes'.
name: x
input: {name: x, shape: [1, 4, 4], frac: 8}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
outputs: []
