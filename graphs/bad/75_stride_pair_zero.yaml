# stride pair zero
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [max_pool: {k: 2, stride: [1, 0]}]
