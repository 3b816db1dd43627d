# output type mismatch
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: {name: y, dtype: fixed16, frac: 8}
    body: [relu]
