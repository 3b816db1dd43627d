# k pair three values
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [conv: {k: [3, 1, 2], out: 4}]
    weights: {synthetic: {seed: 1}}
