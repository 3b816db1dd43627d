# PULP-DroNet v1 as deployed on GAP8 (see docs/graph-format.md for the format).
# 18 node kernels; ids 0..17 in node order are the layer ids of the release's checksums.
# Weights: the release's files (raw little-endian int16), resolved against --weights DIR;
# each `sum` is the release's recorded checksum of the file (sum of its uint16 words).
name: dronet
mode: per_input_channel   # the GAP8 Fixed16 kernels' arithmetic (docs/arithmetic.md)

# The 324x244 HiMax frame, cropped to 200x200 at x=62, y=44; pixels read as Q8.
input:
  name: image
  shape: [1, 200, 200]
  frac: 8
  frame: {width: 324, height: 244, x: 62, y: 44}

nodes:
  # 0: conv 5x5/2 + max-pool 2x2/2, shift 12 + 8 - 11 = 9
  - name: conv1
    inputs: [image]
    output: {name: conv1, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 5, stride: 2, pad: 2, out: 32}]
    epilogue: [max_pool: {k: 2, stride: 2}]
    weights: {file: weights_conv2d_1.hex, frac: 12, sum: 25985189}
    bias: {file: bias_conv2d_1.hex, frac: 11, sum: 1484287}
  # 1
  - name: relu1
    inputs: [conv1]
    output: relu1
    body: [relu]
  # 2: first residual block
  - name: conv2
    inputs: [relu1]
    output: {name: conv2, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 32}]
    epilogue: [relu]
    weights: {file: weights_conv2d_2.hex, frac: 14, sum: 171247369}
    bias: {file: bias_conv2d_2.hex, frac: 11, sum: 1364354}
  # 3
  - name: conv3
    inputs: [conv2]
    output: {name: conv3, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 32}]
    weights: {file: weights_conv2d_3.hex, frac: 14, sum: 215325794}
    bias: {file: bias_conv2d_3.hex, frac: 11, sum: 1369951}
  # 4: 1x1 shortcut from conv1's output (before its ReLU), shift 7
  - name: conv4
    inputs: [conv1]
    output: {name: conv4, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 1, stride: 2, pad: 0, out: 32}]
    weights: {file: weights_conv2d_4.hex, frac: 7, sum: 31883544}
    bias: {file: bias_conv2d_4.hex, frac: 11, sum: 1045420}
  # 5: saturating add
  - name: add1
    inputs: [conv3, conv4]
    output: add1
    body: [add]
  # 6
  - name: relu2
    inputs: [add1]
    output: relu2
    body: [relu]
  # 7: second residual block
  - name: conv5
    inputs: [relu2]
    output: {name: conv5, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 64}]
    epilogue: [relu]
    weights: {file: weights_conv2d_5.hex, frac: 14, sum: 198666713}
    bias: {file: bias_conv2d_5.hex, frac: 11, sum: 3869389}
  # 8
  - name: conv6
    inputs: [conv5]
    output: {name: conv6, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 64}]
    weights: {file: weights_conv2d_6.hex, frac: 14, sum: 401025883}
    bias: {file: bias_conv2d_6.hex, frac: 11, sum: 3442234}
  # 9: 1x1 shortcut from add1 (before its ReLU)
  - name: conv7
    inputs: [add1]
    output: {name: conv7, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 1, stride: 2, pad: 0, out: 64}]
    weights: {file: weights_conv2d_7.hex, frac: 14, sum: 63738646}
    bias: {file: bias_conv2d_7.hex, frac: 11, sum: 3245463}
  # 10
  - name: add2
    inputs: [conv6, conv7]
    output: add2
    body: [add]
  # 11
  - name: relu3
    inputs: [add2]
    output: relu3
    body: [relu]
  # 12: third residual block
  - name: conv8
    inputs: [relu3]
    output: {name: conv8, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 128}]
    epilogue: [relu]
    weights: {file: weights_conv2d_8.hex, frac: 14, sum: 264630086}
    bias: {file: bias_conv2d_8.hex, frac: 11, sum: 7635667}
  # 13
  - name: conv9
    inputs: [conv8]
    output: {name: conv9, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 128}]
    weights: {file: weights_conv2d_9.hex, frac: 14, sum: 194687313}
    bias: {file: bias_conv2d_9.hex, frac: 11, sum: 8031559}
  # 14: 1x1 shortcut from add2 (before its ReLU), shift 12
  - name: conv10
    inputs: [add2]
    output: {name: conv10, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 1, stride: 2, pad: 0, out: 128}]
    weights: {file: weights_conv2d_10.hex, frac: 12, sum: 281798119}
    bias: {file: bias_conv2d_10.hex, frac: 11, sum: 7469135}
  # 15: add + ReLU
  - name: add3
    inputs: [conv9, conv10]
    output: add3
    body: [add]
    epilogue: [relu]
  # 16: steering (flattened channel-major, 128x7x7 = 6272 inputs)
  - name: dense1
    inputs: [add3]
    output: {name: steering, frac: 11}
    body: [linear: {out: 1}]
    weights: {file: weights_dense_1.hex, frac: 11, sum: 204663510}
    bias: {file: bias_dense_1.hex, frac: 11, sum: 0}
  # 17: collision logit (sigmoid on the host side)
  - name: dense2
    inputs: [add3]
    output: {name: collision, frac: 11}
    body: [linear: {out: 1}]
    weights: {file: weights_dense_2.hex, frac: 11, sum: 244332381}
    bias: {file: bias_dense_2.hex, frac: 11, sum: 944}

outputs: [steering, collision]
