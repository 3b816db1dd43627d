# pixel scale zero denominator
name: bad
dtype: float32
input:
  name: x
  shape: [1, 8, 8]
  frame: {width: 8, height: 8, pixel_scale: 1/0}
nodes:
  - name: n
    inputs: [x]
    output: y
    body: [relu]
