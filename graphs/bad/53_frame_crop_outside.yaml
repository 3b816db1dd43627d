# bad graph: frame crop outside
name: bad
input:
  name: x
  shape: [1, 200, 200]
  frac: 8
  frame: {width: 324, height: 244, x: 130, y: 44}
nodes:
  - name: r
    inputs: [x]
    output: y
    body: [relu]
