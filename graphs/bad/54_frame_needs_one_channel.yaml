# bad graph: frame needs one channel
name: bad
input:
  name: x
  shape: [3, 8, 8]
  frac: 8
  frame: {width: 16, height: 16}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
