# ceil mode not bool
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [avg_pool: {k: 2, ceil_mode: 2}]
