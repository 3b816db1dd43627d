# A small DroNet-shaped graph with a camera input, for fast application runs on gap8-emu:
# the 324x244 frame cropped to 32x32 at (146, 106), a strided conv and the two heads.
name: tiny_camera
mode: per_input_channel
input:
  name: image
  shape: [1, 32, 32]
  frac: 8
  frame: {width: 324, height: 244, x: 146, y: 106}
nodes:
  - name: conv1
    inputs: [image]
    output: {name: conv1, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 8}]
    epilogue: [relu]
    weights: {synthetic: {seed: 1, range: [-256, 255]}, frac: 12}
    bias: {synthetic: {seed: 2, range: [-256, 255]}, frac: 11}
  - name: dense1
    inputs: [conv1]
    output: {name: steering, frac: 11}
    body: [linear: {out: 1}]
    weights: {synthetic: {seed: 3, range: [-256, 255]}, frac: 11}
    bias: {synthetic: {seed: 4, range: [-256, 255]}, frac: 11}
  - name: dense2
    inputs: [conv1]
    output: {name: collision, frac: 11}
    body: [linear: {out: 1}]
    weights: {synthetic: {seed: 5, range: [-256, 255]}, frac: 11}
    bias: {synthetic: {seed: 6, range: [-256, 255]}, frac: 11}
outputs: [steering, collision]
