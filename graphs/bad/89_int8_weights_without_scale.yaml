# int8 weights without scale
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [conv: {k: 3, out: 4}]
    weights: {synthetic: {seed: 1}, dtype: int8}
