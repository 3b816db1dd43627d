# pad quad ge kernel
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [conv: {k: [3, 1], pad: [1, 1, 0, 0], out: 4}]
    weights: {synthetic: {seed: 1}}
