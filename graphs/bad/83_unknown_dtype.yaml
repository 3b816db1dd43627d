# unknown dtype
name: bad
dtype: float64
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [relu]
