# avg pool too many taps
name: bad
dtype: float32
input:
  name: x
  shape: [4, 8, 8]
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [avg_pool: {k: [300, 300]}]
