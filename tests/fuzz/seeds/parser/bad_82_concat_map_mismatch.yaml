# concat map mismatch
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: p
    body: [max_pool: {k: 2}]
  - name: c
    inputs: [x, p]
    output: y
    body: [concat]
