# tiny_camera with concats, for the application's paths with L2 views: the camera frame is
# copied into a concat with its ReLU (the network input cannot be placed), two convs write
# straight into their slices of the heads' input.
name: tiny_camera_concat
mode: per_input_channel
input:
  name: image
  shape: [1, 32, 32]
  frac: 8
  frame: {width: 324, height: 244, x: 146, y: 106}
nodes:
  - name: pos
    inputs: [image]
    output: pos
    body: [relu]
  - name: wide
    inputs: [image, pos]
    output: wide
    body: [concat]
  - name: conv1
    inputs: [wide]
    output: {name: conv1, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 8}]
    epilogue: [relu]
    weights: {synthetic: {seed: 1, range: [-256, 255]}, frac: 12}
    bias: {synthetic: {seed: 2, range: [-256, 255]}, frac: 11}
  - name: conv1b
    inputs: [wide]
    output: {name: conv1b, frac: 11}
    body: [conv: {k: 1, stride: 2, pad: 0, out: 4}]
    weights: {synthetic: {seed: 7, range: [-256, 255]}, frac: 12}
  - name: cat
    inputs: [conv1, conv1b]
    output: cat
    body: [concat]
  - name: dense1
    inputs: [cat]
    output: {name: steering, frac: 11}
    body: [linear: {out: 1}]
    weights: {synthetic: {seed: 3, range: [-256, 255]}, frac: 11}
    bias: {synthetic: {seed: 4, range: [-256, 255]}, frac: 11}
  - name: dense2
    inputs: [cat]
    output: {name: collision, frac: 11}
    body: [linear: {out: 1}]
    weights: {synthetic: {seed: 5, range: [-256, 255]}, frac: 11}
    bias: {synthetic: {seed: 6, range: [-256, 255]}, frac: 11}
outputs: [steering, collision]
