# frac in float input
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
  frac: 8
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [relu]
