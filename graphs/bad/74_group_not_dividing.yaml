# group not dividing
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [conv: {k: 3, group: 3, out: 3}]
    weights: {synthetic: {seed: 1}}
