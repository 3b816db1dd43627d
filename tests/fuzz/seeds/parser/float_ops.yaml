# Every op of the float reference in one small float32 graph with synthetic parameters:
# a non-square strided conv with asymmetric padding, a depthwise conv, ReLU6 (clip),
# average pooling with ceil_mode, a concat, leaky_relu, channel slices, flatten, a linear
# head, softmax and sigmoid.
name: float_ops
dtype: float32
input:
  name: x
  shape: [1, 20, 12]
  frame: {width: 32, height: 24, x: 4, y: 2, pixel_scale: 1/255}
nodes:
  - name: conv_a
    inputs: [x]
    output: a
    prologue: [set_bias]
    body: [conv: {k: [5, 3], stride: [2, 1], pad: [2, 1, 1, 1], out: 8}]
    weights: {synthetic: {seed: 1, range: [-64, 64]}}
    bias: {synthetic: {seed: 2, range: [-32, 32]}}
  - name: relu6
    inputs: [a]
    output: a6
    body: [clip: {min: 0, max: 6}]
  - name: dw
    inputs: [a6]
    output: d
    prologue: [set_bias]
    body: [conv: {k: 3, pad: 1, group: 8, out: 8}]
    weights: {synthetic: {seed: 3, range: [-128, 128]}}
    bias: {synthetic: {seed: 4}}
  - name: pool
    inputs: [d]
    output: p
    body: [avg_pool: {k: 3, stride: 2, pad: 1, ceil_mode: true}]
  - name: pool_a
    inputs: [a6]
    output: pa
    body: [max_pool: {k: [3, 2], stride: 2, pad: [1, 1, 1, 0], ceil_mode: true}]
  - name: cat
    inputs: [p, pa]
    output: c
    body: [concat]
  - name: leaky
    inputs: [c]
    output: l
    body: [leaky_relu: {alpha: 0.1}]
  - name: flat
    inputs: [l]
    output: f
    body: [flatten]
  - name: fc
    inputs: [f]
    output: logits
    body: [linear: {out: 5}]
    weights: {synthetic: {seed: 5, range: [-16, 16]}}
    bias: {synthetic: {seed: 6}}
  - name: head
    inputs: [logits]
    output: first
    body: [slice: {begin: 0, end: 1}]
  - name: collision
    inputs: [first]
    output: collision
    body: [sigmoid]
  - name: rest
    inputs: [logits]
    output: rest
    body: [slice: {begin: 1, end: 5}]
  - name: classes
    inputs: [rest]
    output: probs
    body: [softmax]
outputs: [collision, probs]
